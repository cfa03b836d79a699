// DoseSourcesOverlay: the radiation sources of the flight log open in the inspector (issue 23
// §2), on that log's CloudView: a marker at each estimate, "source k" with its activity and σ
// (µSv/h at 1 m), and its 95 % position ellipsoid as a wireframe (cloud_ellipsoid.h).
// The estimate is `kestrel-tool dose-sources LOG --json` (onboard/dose/README.md) run in a ToolJob
// — the fit takes seconds to tens of seconds, so the window stays responsive — and read with
// parseDoseSourcesJson (dose_sources_result.h). status() says where it stands: locating, the
// sources found (with the model's criterion), none, or why there is no estimate (the tool
// missing or failing, its output not understood). start() again or clear() cancels a run still
// going and removes what was shown; nothing half-read is ever shown.
// Units: m, world frame; µSv/h at 1 m. GUI thread only.
#pragma once

#include <QColor>
#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "kestrel/station/logs/dose_sources_result.h"
#include "kestrel/widgets/cloud_ellipsoid.h"
#include "kestrel/widgets/cloud_markers.h"

namespace kestrel::widgets {
class CloudView;
}

namespace kestrel::station {

class ToolJob;

// The markers and ellipsoids of an estimate, strongest source first (the tool's order). A source
// whose ellipsoid the tool could not give (null semi-axes or axes) has a marker only.
std::vector<widgets::CloudMarker> doseSourceMarkers(const DoseSourcesResult& r);
std::vector<widgets::CloudEllipsoid> doseSourceEllipsoids(const DoseSourcesResult& r);

class DoseSourcesOverlay : public QObject {
    Q_OBJECT
  public:
    static constexpr char kMarkerSet[] = "dose-sources";  // the view's marker set
    static QColor colour();                               // markers and ellipsoids

    explicit DoseSourcesOverlay(widgets::CloudView* view, QObject* parent = nullptr);
    ~DoseSourcesOverlay() override;

    // Estimates the sources of `log` with `tool` (kestrel-tool); what was shown is removed now.
    void start(const QString& tool, const QString& log);
    // The same with the tool's own arguments (`dose-sources … --json`), e.g. --readings. With
    // keep_shown, the estimate shown stays until this run's replaces it (status: "updating"); a
    // run that fails removes it all the same.
    void run(const QString& tool, const QStringList& args, bool keep_shown = false);
    void clear();  // cancels a run, removes markers and ellipsoids, status empty
    bool running() const;
    // One line for the operator, in the current language (empty after clear()).
    QString status() const;
    const std::optional<DoseSourcesResult>& result() const { return result_; }

  signals:
    void changed();  // status, result or what the view shows changed

  private:
    enum class State { None, Locating, Failed, Unreadable, Estimated };
    void onFinished();
    void show();
    QString estimateText() const;  // of result_
    void setState(State state, const QString& reason = {});

    widgets::CloudView* view_;
    ToolJob* job_ = nullptr;  // the current run's (owned as a child)
    std::optional<DoseSourcesResult> result_;
    State state_ = State::None;
    QString reason_;  // Failed, Unreadable: why
};

}  // namespace kestrel::station
