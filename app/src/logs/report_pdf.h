// The mission report's PDF (mission_report.h): a title block (site, date, vehicle, operator,
// log), the Table 7.1 summary as a table with units, the failsafes and messages in flight, the
// hottest dose spots, the log's integrity, then one figure per page with its number and caption;
// every page numbered "page k of n". A4 landscape at 150 dpi. GUI thread only (QPainter).
#pragma once

#include <QPainter>
#include <QRectF>
#include <QString>
#include <functional>
#include <vector>

#include "kestrel/station/logs/flight_log_analysis.h"
#include "kestrel/station/logs/mission_report.h"

namespace kestrel::station {

struct PdfFigure {
    QString caption;
    std::function<void(QPainter& painter, const QRectF& target)> render;
};

// Returns false + *error when the file cannot be written.
bool writeReportPdf(const FlightAnalysis& analysis, const ReportOptions& options,
                    const std::vector<PdfFigure>& figures, const QString& path, QString* error);

}  // namespace kestrel::station
