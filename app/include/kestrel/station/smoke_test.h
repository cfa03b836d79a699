// SmokeTest: `kestrel-station --smoke-test`. Watches a Link (and the simulator, if any) and
// decides once: the first TEL → done(true, "ok (first TEL after N ms)"); a refused key, a dead
// simulator or no TEL within the timeout (20 s) → done(false, reason). GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <chrono>

#include "kestrel/station/link/link.h"

namespace kestrel::station {

class SmokeTest : public QObject {
    Q_OBJECT
  public:
    explicit SmokeTest(Link& link, std::chrono::milliseconds timeout = std::chrono::seconds(20),
                       QObject* parent = nullptr);

    void fail(const QString& reason);  // e.g. the simulator died
    bool finished() const { return finished_; }

  signals:
    // `line` is what the program prints: "smoke-test: ok (...)" or "smoke-test: failed: ...".
    void done(bool ok, const QString& line);

  private:
    void finish(bool ok, const QString& line);

    QElapsedTimer since_start_;
    QTimer timeout_;
    bool finished_ = false;
};

}  // namespace kestrel::station
