#include "kestrel/station/station.h"

namespace kestrel::station {

Station::Station(QObject* parent) : QObject(parent), window_(std::make_unique<MainWindow>(link_)) {
    connect(&sim_, &SimProcess::ready, this, [this](const Endpoint& endpoint) {
        window_->report(
            rllc::Level::Info,
            tr("kestrel-onboard listens on %1:%2").arg(endpoint.host).arg(endpoint.port));
        link_.open(endpoint);
    });
    connect(&sim_, &SimProcess::failed, this, [this](const QString& reason) {
        // The daemon is gone: stop reconnecting to a port nobody listens on.
        link_.close();
        window_->report(rllc::Level::Fatal, tr("simulator: %1").arg(reason));
        emit simFailed(reason);
    });
}

Station::~Station() {
    link_.close();
    sim_.stop();
}

void Station::startSim(const SimConfig& config) {
    window_->report(rllc::Level::Info,
                    tr("starting %1 --sim %2").arg(config.onboard_path, config.scenario));
    sim_.start(config);
}

void Station::connectTo(const Endpoint& endpoint) {
    link_.open(endpoint);
}

}  // namespace kestrel::station
