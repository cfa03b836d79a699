// TcpLink against an in-process RLLC server: login with the right key, refusal of a wrong key
// (reported, retried only at the backoff's pace), reconnect after a server drop. And Backoff.
#include <QSignalSpy>
#include <QTest>

#include "kestrel/station/backoff.h"
#include "kestrel/station/tcp_link.h"
#include "rllc_test_server.h"

using namespace kestrel::station;
using State = LinkStatus::State;
using namespace std::chrono_literals;

class TestTcpLink : public QObject {
    Q_OBJECT
  private slots:
    void backoffDoublesToEightSecondsAndResets() {
        Backoff b;
        const long expected[] = {500, 1000, 2000, 4000, 8000, 8000};
        for (long ms : expected)
            QCOMPARE(b.next().count(), ms);
        b.reset();
        QCOMPARE(b.next().count(), 500);
    }

    void rightKeyConnectsAsPilot() {
        RllcTestServer server("secret-key");
        TcpLink link;
        QSignalSpy tel(&link, &Link::telemetryReceived);
        QSignalSpy msg(&link, &Link::messageReceived);
        QSignalSpy sent(&link, &Link::lineSent);
        QSignalSpy received(&link, &Link::lineReceived);
        QVERIFY(!link.send(QStringLiteral("PING")));  // not connected: nothing sent
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("secret-key")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QVERIFY(link.status().role == kestrel::rllc::Role::Pilot);
        QTRY_COMPARE_WITH_TIMEOUT(tel.count(), 1, 5000);
        const auto t = tel.at(0).at(0).value<kestrel::rllc::Telemetry>();
        QCOMPARE(t.yaw, 90.0);
        QCOMPARE(t.battery, 99.0);
        QTRY_COMPARE_WITH_TIMEOUT(msg.count(), 1, 5000);
        QCOMPARE(msg.at(0).at(1).toString(), QStringLiteral("Server"));
        QCOMPARE(msg.at(0).at(2).toString(), QStringLiteral("Server Started"));
        QVERIFY(received.at(0).at(0).toString().startsWith(QStringLiteral("HELLO RLLC/1")));
        QVERIFY(sent.at(0).at(0).toString().startsWith(QStringLiteral("AUTH ")));
        QVERIFY(link.send(QStringLiteral("PING abc")));
        QTRY_VERIFY_WITH_TIMEOUT(
            !received.isEmpty() && received.last().at(0).toString() == QStringLiteral("PONG abc"),
            5000);
        link.close();
        QCOMPARE(link.status().state, State::Disconnected);
    }

    void secondClientIsObserver() {
        RllcTestServer server("k");
        TcpLink a, b;
        a.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(a.status().state, State::Connected, 5000);
        b.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(b.status().state, State::Connected, 5000);
        QVERIFY(b.status().role == kestrel::rllc::Role::Observer);
    }

    void wrongKeyFailsWithReasonAndBacksOff() {
        RllcTestServer server("right");
        TcpLink link;
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("wrong")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Failed, 5000);
        const LinkStatus s = link.status();
        QVERIFY(s.auth_failed);
        QVERIFY2(!s.reason.isEmpty(), "the failure names a reason");
        QCOMPARE(s.retry_in_ms, 500);
        QCOMPARE(server.logins(), 0);
        // No tight loop: within the first 300 ms nothing is retried.
        QTest::qWait(300);
        QCOMPARE(server.connections(), 1);
        // The next failure waits longer.
        QTRY_COMPARE_WITH_TIMEOUT(server.connections(), 2, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(
            link.status().state == State::Failed && link.status().retry_in_ms == 1000, 3000);
    }

    void serverDropReconnectsWithBackoff() {
        RllcTestServer server("k");
        TcpLink link;
        QSignalSpy status(&link, &Link::statusChanged);
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        server.dropAll();
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Reconnecting, 5000);
        QCOMPARE(link.status().retry_in_ms, 500);
        QVERIFY(!link.status().auth_failed);
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QCOMPARE(server.connections(), 2);
        // A successful login reset the backoff: the next drop waits 0.5 s again.
        server.dropAll();
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Reconnecting, 5000);
        QCOMPARE(link.status().retry_in_ms, 500);
    }

    void refusedConnectionRetries() {
        quint16 port;
        {
            QTcpServer probe;  // a port that nobody listens on once probe is gone
            QVERIFY(probe.listen(QHostAddress::LocalHost, 0));
            port = probe.serverPort();
        }
        TcpLink link;
        link.open({QStringLiteral("127.0.0.1"), port, QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Reconnecting, 5000);
        QVERIFY(!link.status().reason.isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(
            link.status().state == State::Reconnecting && link.status().retry_in_ms == 1000, 3000);
    }
};

QTEST_MAIN(TestTcpLink)
#include "tst_tcp_link.moc"
