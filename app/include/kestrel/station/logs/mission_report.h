// MissionReport: the seed's Appendix C for one flight log (issue 8 §3–4), as PNG figures, a PDF
// and the Table 7.1 summary, written into one folder:
//
//   summary.txt     Table 7.1 row + Kestrel's figures, failsafes, damage note, hot spots
//   summary.json    the same as one JSON object (keys as in FlightSummary)
//   position.png    target vs actual X, Y and height over time (Figure C.1)
//   plan.png        plan view of the actual and target path over the re-projected cloud (C.2)
//   deviation.png   polar plot of the lateral deviation from the target (C.3)
//   slam.png        SLAM update time per fix, fix spacing and residual per fix (C.4; see below)
//   velocity.png    velocity estimator output against the differentiated raw fixes (C.5)
//   radiation.png   dose rate along the path with the hottest spots (only with dose data)
//   dose_spots.csv  the hottest spots: t, x, y, z, rate (only with dose data)
//   report.pdf      a title block (site, date, vehicle, operator, log), the summary, the
//                   failsafes, warnings and errors in flight and the hottest spots as tables,
//                   then one captioned figure per page; pages numbered (report_pdf.h)
//
// The seed's Figure C.4 plots each fix's processing time: black-box format 2 records it
// (slam_fix.update_ms), and slam.png plots it with the time between consecutive fixes (a slow or
// rejected match shows up as a gap) and the match's residual; the summary gives its median and
// p99. A format-1 log does not record it: slam.png then says "not recorded in this log" in its
// title and draws the spacing only, and the summary says so (JSON: null).
//
// Rendering uses Qt Charts off screen: a QApplication must exist (QT_QPA_PLATFORM=offscreen is
// enough; `kestrel-station --report` sets it when there is no display). GUI thread only.
#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

#include "kestrel/station/logs/flight_log_analysis.h"

namespace kestrel::station {

struct ReportOptions {
    QSize figure_size{1400, 900};  // px of each PNG
    // The PDF's title block ("not given" when empty): where the flight was and who flew it.
    // (Initialised: aggregate initialisers may leave them out.)
    QString site = {};
    QString operator_name = {};
};

// The Table 7.1 summary as text lines (English: it is a record, like the log).
QString summaryText(const FlightAnalysis& analysis);
// The summary as one JSON object.
QByteArray summaryJson(const FlightAnalysis& analysis);

// Writes the report into `dir` (created if missing). Returns false + *error (the file that could
// not be written and why); `written` lists the files written, in order.
bool writeMissionReport(const FlightAnalysis& analysis, const QString& dir,
                        const ReportOptions& options, QStringList* written, QString* error);

}  // namespace kestrel::station
