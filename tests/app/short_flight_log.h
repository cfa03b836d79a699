// A short black-box log written for the station's tests: a 20 s flight along +x at 0.2 m/s, 1 m
// up; with_dose: a dose rate of 10 µSv/h per metre of x (so the hottest, 40 µSv/h, is at the
// end); a scan every 2 s with one return 1 m ahead, so each cloud point lies on the path's line,
// 1 m beyond where the vehicle was (11 points re-projected).
#pragma once

#include <QString>
#include <QtGlobal>

#include "kestrel/protocol/blackbox/log_writer.h"

inline QString writeShortFlightLog(const QString& path, bool with_dose) {
    namespace bb = kestrel::protocol::blackbox;

    bb::FlightHeader h;
    h.start_wall_time = "2026-12-14T10:00:00.000Z";
    h.daemon_version = "test";
    h.scenario = "unit";
    std::string error;
    auto w = bb::LogWriter::create(path.toStdString(), h, bb::WriterOptions{bb::SyncMode::Normal},
                                   &error);
    if (!w) qFatal("%s", error.c_str());
    for (int k = 0; k <= 2000; ++k) {
        const double t = k * 0.01, x = 0.2 * t;
        w->append(bb::CommandRecord{t, 0, 0, 0, 0.5, true});
        w->append(bb::SetpointRecord{t, x, 0, 1, 0, 0, 0, 0});
        bb::TruthRecord tr;
        tr.t = t, tr.x = x, tr.z = 1, tr.vx = 0.2;
        w->append(tr);
        w->append(bb::EstimatorRecord{t, x, 0, 1, 0.2, 0, 0, 0, 0, 0});
        if (k % 25 == 0) {
            bb::SlamFixRecord f;
            f.t = t, f.x = x, f.z = 1, f.rms = 0.02, f.inliers = 300;
            w->append(f);
        }
        if (with_dose && k % 10 == 0) w->append(bb::DoseRecord{t, 10.0 * x});
        if (k % 200 == 0) {
            bb::LidarRecord scan;
            scan.t = t;
            scan.first_bearing = 0;
            scan.bearing_step = 0.01;
            scan.ranges = {1.0f};
            w->append(scan);
        }
        if (k % 10 == 0) w->commit();
    }
    if (!w->close(20.0)) qFatal("%s", w->lastError().c_str());
    return path;
}
