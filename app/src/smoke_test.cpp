#include "kestrel/station/smoke_test.h"

namespace kestrel::station {

SmokeTest::SmokeTest(Link& link, std::chrono::milliseconds timeout, QObject* parent)
    : QObject(parent) {
    since_start_.start();
    timeout_.setSingleShot(true);
    connect(&timeout_, &QTimer::timeout, this, [this, timeout, &link] {
        const LinkStatus s = link.status();
        QString why = tr("no TEL within %1 s (link: %2)")
                          .arg(static_cast<double>(timeout.count()) / 1000.0)
                          .arg(describe(s.state));
        if (!s.reason.isEmpty()) why += QStringLiteral(", ") + s.reason;
        fail(why);
    });
    timeout_.start(timeout);
    connect(&link, &Link::telemetryReceived, this, [this] {
        finish(true, tr("smoke-test: ok (first TEL after %1 ms)").arg(since_start_.elapsed()));
    });
    connect(&link, &Link::statusChanged, this, [this](const LinkStatus& s) {
        if (s.auth_failed) fail(tr("login refused: %1").arg(s.reason));
    });
}

void SmokeTest::fail(const QString& reason) {
    finish(false, tr("smoke-test: failed: %1").arg(reason));
}

void SmokeTest::finish(bool ok, const QString& line) {
    if (finished_) return;
    finished_ = true;
    timeout_.stop();
    emit done(ok, line);
}

}  // namespace kestrel::station
