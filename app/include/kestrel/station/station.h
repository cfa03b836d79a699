// Station: the wiring of one kestrel-station — a TcpLink, the MainWindow on it and, for --sim,
// the SimProcess whose announced endpoint the link connects to. main() and the end-to-end GUI
// test build the same object. GUI thread only.
#pragma once

#include <QObject>

#include <memory>

#include "kestrel/station/link/sim_process.h"
#include "kestrel/station/link/tcp_link.h"
#include "kestrel/station/main_window.h"

namespace kestrel::station {

class Station : public QObject {
    Q_OBJECT
  public:
    explicit Station(QObject* parent = nullptr);
    ~Station() override;

    // Starts the daemon as a child; connects once it listens. Its failure is shown and signalled.
    void startSim(const SimConfig& config);
    void connectTo(const Endpoint& endpoint);

    TcpLink& link() { return link_; }
    MainWindow& window() { return *window_; }
    SimProcess& sim() { return sim_; }

  signals:
    void simFailed(const QString& reason);

  private:
    TcpLink link_;
    SimProcess sim_;
    std::unique_ptr<MainWindow> window_;
};

}  // namespace kestrel::station
