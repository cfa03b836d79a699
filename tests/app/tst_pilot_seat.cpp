// The pilot seat on the station's side (RLLC.md §4.1, §5.7): TcpLink follows ROLE pushes and
// keeps a quiet session alive with PING; PilotSeatControls offers the right actions and sends
// the right lines.
#include <QAction>
#include <QSignalSpy>
#include <QTest>
#include <QWidget>

#include <algorithm>

#include "kestrel/station/link/tcp_link.h"
#include "kestrel/station/pilot/pilot_seat_controls.h"
#include "rllc_test_server.h"

using namespace kestrel::station;
using kestrel::rllc::Role;
using State = LinkStatus::State;
using namespace std::chrono_literals;

namespace {

LinkStatus connectedAs(Role role) {
    LinkStatus s;
    s.state = State::Connected;
    s.role = role;
    return s;
}

}  // namespace

class TestPilotSeat : public QObject {
    Q_OBJECT
  private slots:
    void quietLinkSendsPing() {
        RllcTestServer server("k");
        TcpLinkConfig config;
        config.keepalive = 200ms;
        TcpLink link(nullptr, config);
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(std::count(server.received().begin(), server.received().end(),
                                            std::string("PING")) >= 2,
                                 5000);
        link.close();
    }

    void rolePushesUpdateTheStatus() {
        RllcTestServer server("k");
        TcpLink link;
        QSignalSpy roles(&link, &Link::roleChanged);
        QSignalSpy problems(&link, &Link::problem);
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QVERIFY(link.status().role == Role::Pilot);
        QCOMPARE(roles.count(), 1);

        server.pushAll("ROLE pilot session=1 pilot=1 requests=3,4");
        QTRY_COMPARE_WITH_TIMEOUT(link.status().seat.requests.size(), qsizetype(2), 5000);
        QCOMPARE(link.status().seat.requests.at(1), quint64(4));
        QCOMPARE(link.status().seat.session.value_or(0), quint64(1));
        QCOMPARE(roles.count(), 1);  // still pilot: no role change

        server.pushAll("ROLE observer session=1 pilot=3 requests=none");
        QTRY_VERIFY_WITH_TIMEOUT(link.status().role == Role::Observer, 5000);
        QCOMPARE(roles.count(), 2);
        QCOMPARE(link.status().seat.pilot.value_or(0), quint64(3));
        QVERIFY(!link.status().seat.free);
        QVERIFY(link.status().seat.requests.isEmpty());

        server.pushAll("ROLE observer session=1 pilot=none requests=none");
        QTRY_VERIFY_WITH_TIMEOUT(link.status().seat.free, 5000);
        QVERIFY(!link.status().seat.pilot);

        server.pushAll("ROLE captain");
        QTRY_COMPARE_WITH_TIMEOUT(problems.count(), 1, 5000);
        QVERIFY(link.status().role == Role::Observer);  // unchanged by a bad line
        link.close();
    }

    void observerIsOfferedClaimAndRequest() {
        QWidget window;
        PilotSeatControls seat(&window);
        QSignalSpy lines(&seat, &PilotSeatControls::command);
        QSignalSpy notices(&seat, &PilotSeatControls::notice);
        QVERIFY(!seat.action(PilotSeatControls::Claim)->isEnabled());  // not connected
        seat.setStatus(connectedAs(Role::Observer));
        QVERIFY(seat.action(PilotSeatControls::Claim)->isEnabled());
        QVERIFY(seat.action(PilotSeatControls::Request)->isEnabled());
        QVERIFY(!seat.action(PilotSeatControls::Release)->isEnabled());
        QVERIFY(!seat.action(PilotSeatControls::Grant)->isEnabled());
        QCOMPARE(notices.count(), 1);
        QVERIFY(notices.at(0).at(0).toString().contains(QStringLiteral("observer")));
        seat.action(PilotSeatControls::Claim)->trigger();
        seat.action(PilotSeatControls::Request)->trigger();
        QCOMPARE(lines.count(), 2);
        QCOMPARE(lines.at(0).at(0).toString(), QStringLiteral("PILOT claim"));
        QCOMPARE(lines.at(1).at(0).toString(), QStringLiteral("PILOT request"));

        // The seat becomes free: say so; asking makes no sense then, claiming does.
        LinkStatus free = connectedAs(Role::Observer);
        free.seat.free = true;
        seat.setStatus(free);
        QCOMPARE(notices.count(), 2);
        QVERIFY(notices.at(1).at(0).toString().contains(QStringLiteral("free")));
        QVERIFY(!seat.action(PilotSeatControls::Request)->isEnabled());
        QVERIFY(seat.action(PilotSeatControls::Claim)->isEnabled());
    }

    void pilotHandsOverToTheRequester() {
        QWidget window;
        PilotSeatControls seat(&window);
        QSignalSpy lines(&seat, &PilotSeatControls::command);
        QSignalSpy notices(&seat, &PilotSeatControls::notice);
        seat.setStatus(connectedAs(Role::Pilot));
        QCOMPARE(notices.count(), 0);  // the pilot needs no warning
        QVERIFY(seat.action(PilotSeatControls::Release)->isEnabled());
        QVERIFY(!seat.action(PilotSeatControls::Claim)->isEnabled());
        QVERIFY(!seat.action(PilotSeatControls::Grant)->isEnabled());
        LinkStatus asked = connectedAs(Role::Pilot);
        asked.seat.requests = {7};
        seat.setStatus(asked);
        QCOMPARE(notices.count(), 1);
        QVERIFY(notices.at(0).at(0).toString().contains(QStringLiteral("7")));
        QVERIFY(seat.action(PilotSeatControls::Grant)->isEnabled());
        seat.action(PilotSeatControls::Grant)->trigger();
        QCOMPARE(lines.last().at(0).toString(), QStringLiteral("PILOT grant 7"));
        seat.setStatus(asked);  // the same request again: no second notice
        QCOMPARE(notices.count(), 1);
        seat.setStatus(connectedAs(Role::Observer));  // handed over
        QCOMPARE(notices.count(), 2);
        seat.action(PilotSeatControls::Release)->trigger();  // disabled: nothing sent
        QCOMPARE(lines.count(), 1);
    }
};

QTEST_MAIN(TestPilotSeat)
#include "tst_pilot_seat.moc"
