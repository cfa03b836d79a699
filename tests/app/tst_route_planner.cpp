// RoutePlannerFeed through the real MainWindow wiring (RLLC.md §5.2.1), against a RecordingLink
// that answers PLAN like a daemon: a map click sends PLAN; straight=yes sends FOLLOW <id>;
// straight=no shows the route (map, 3D view) and the confirmation bar and sends FOLLOW only after
// Fly route; Cancel sends nothing and removes it; a refusal shows its reason and flies nothing; an
// old daemon's ERR unknown falls back to GOTO for the connection; ROUTE done / cancelled remove the
// route, abandoned shows it in the warning colour for a while; another session's proposal never
// brings up the bar; an observer cannot confirm. Offscreen.
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>

#include "kestrel/station/inspector/inspector_window.h"
#include "kestrel/station/link/command_sender.h"
#include "kestrel/station/link/rllc_commands.h"
#include "kestrel/station/main_window.h"
#include "kestrel/station/pilot/route_planner_feed.h"
#include "kestrel/station/pilot/station_controls.h"
#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/map_view.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/route_confirm_bar.h"
#include "recording_link.h"

using namespace kestrel::station;
using kestrel::widgets::Route;

namespace {

const QString kRoutePoints =
    QStringLiteral("0.02,0.01,1.50;3.10,2.40,1.50;7.90,2.10,1.50;8.00,-2.00,1.50");

QString routeLine(int id, const QString& state, const QString& points = kRoutePoints) {
    return QStringLiteral("ROUTE %1 %2 11.93 %3").arg(id).arg(state, points);
}

kestrel::rllc::Telemetry hovering() {
    kestrel::rllc::Telemetry t;
    t.mode = "hold";
    t.z = t.tz = 1.5;
    return t;
}

int logEntries(const MainWindow& w, const QString& needle) {
    int n = 0;
    const auto* model = w.messageLog()->model();
    for (int r = 0; r < model->rowCount(); ++r)
        if (model->entry(r).text.contains(needle)) ++n;
    return n;
}

// A daemon's answers: PLAN → its ROUTE line, then `plan_reply` (with the ROUTE line left out
// when `route` is false); FOLLOW and GOTO → OK.
struct Daemon {
    RecordingLink& link;
    QString plan_reply;
    int id = 4;
    bool route = true;

    void install() {
        link.responder = [this](const QString& line) -> QString {
            const QString verb = verbOf(line);
            if (verb == QLatin1String("PLAN")) {
                if (route) link.injectStream(routeLine(id, QStringLiteral("proposed")));
                return plan_reply;
            }
            if (verb == QLatin1String("FOLLOW")) return QStringLiteral("OK FOLLOW legs=3");
            return QStringLiteral("OK ") + verb;
        };
    }
};

// The station's window, connected and hovering at 1.5 m, its map clicked at (8, -2).
struct Station {
    RecordingLink link;
    MainWindow window{link, nullptr, {.gamepad = false}};
    Daemon daemon{link, {}};

    explicit Station(const QString& plan_reply,
                     kestrel::rllc::Role role = kestrel::rllc::Role::Pilot) {
        daemon.plan_reply = plan_reply;
        daemon.install();
        link.setConnected(true, role);
        emit link.telemetryReceived(hovering());
    }
    void click() { emit window.map()->waypointRequested(8.0, -2.0); }
    kestrel::widgets::RouteConfirmBar& bar() { return *window.routeBar(); }
    const std::optional<Route>& mapRoute() { return window.map()->route(); }
    const std::optional<Route>& route3d() { return window.inspector()->view()->route(); }
};

const QString kAround = QStringLiteral("OK PLAN id=4 straight=no legs=3 length=11.93");
const QString kStraight = QStringLiteral("OK PLAN id=4 straight=yes legs=1 length=8.25");

}  // namespace

class TestRoutePlanner : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void clickSendsPlanAtTheTargetHeight() {
        Station s(QString{});  // no reply yet
        s.click();
        QCOMPARE(s.link.sent, QStringList{QStringLiteral("PLAN 8.000 -2.000 1.500")});
        QVERIFY(s.bar().isHidden());
        QVERIFY(!s.mapRoute());  // nothing shown before the reply names the route
    }

    void straightLineIsFlownAtOnce() {
        Station s(kStraight);
        s.click();
        QCOMPARE(s.link.sent, (QStringList{QStringLiteral("PLAN 8.000 -2.000 1.500"),
                                           QStringLiteral("FOLLOW 4")}));
        QVERIFY(s.bar().isHidden());
        s.link.injectStream(routeLine(4, QStringLiteral("flying")));
        QVERIFY(s.mapRoute());
        QCOMPARE(s.mapRoute()->style, Route::Style::Flying);
    }

    void detourIsShownAndFlownOnlyAfterConfirmation() {
        Station s(kAround);
        s.click();
        QCOMPARE(s.link.sent, QStringList{QStringLiteral("PLAN 8.000 -2.000 1.500")});
        // On the map and in 3D: the route's four points, dashed (proposed).
        QVERIFY(s.mapRoute());
        QCOMPARE(s.mapRoute()->id, std::uint64_t(4));
        QCOMPARE(s.mapRoute()->style, Route::Style::Proposed);
        QCOMPARE(s.mapRoute()->points.size(), std::size_t(4));
        QCOMPARE(s.mapRoute()->points[1][0], 3.10);
        QCOMPARE(s.mapRoute()->points.back()[1], -2.00);
        QVERIFY(s.route3d());
        QCOMPARE(*s.route3d(), *s.mapRoute());
        // The bar asks, and Fly route is the pilot's to press.
        QVERIFY(!s.bar().isHidden());
        QCOMPARE(s.bar().text(), QStringLiteral("Route around obstacles: 3 legs, 11.9 m"));
        QVERIFY(s.bar().flyButton()->isEnabled());
        QTest::mouseClick(s.bar().flyButton(), Qt::LeftButton);
        QCOMPARE(s.link.sent, (QStringList{QStringLiteral("PLAN 8.000 -2.000 1.500"),
                                           QStringLiteral("FOLLOW 4")}));
        QVERIFY(s.bar().isHidden());
        // The daemon flies it (the map stream repeats the line): solid; then done: removed.
        s.link.injectStream(routeLine(4, QStringLiteral("flying")));
        s.link.injectStream(routeLine(4, QStringLiteral("flying")));
        QCOMPARE(s.mapRoute()->style, Route::Style::Flying);
        QCOMPARE(s.route3d()->style, Route::Style::Flying);
        s.link.injectStream(routeLine(4, QStringLiteral("proposed")));  // a late copy
        QCOMPARE(s.mapRoute()->style, Route::Style::Flying);
        s.link.injectStream(routeLine(4, QStringLiteral("done")));
        QVERIFY(!s.mapRoute());
        QVERIFY(!s.route3d());
        QCOMPARE(s.link.sent.size(), 2);
    }

    void cancelSendsNothingAndRemovesTheRoute() {
        Station s(kAround);
        s.click();
        QVERIFY(s.mapRoute());
        QTest::mouseClick(s.bar().cancelButton(), Qt::LeftButton);
        QCOMPARE(s.link.sent, QStringList{QStringLiteral("PLAN 8.000 -2.000 1.500")});
        QVERIFY(!s.mapRoute());
        QVERIFY(!s.route3d());
        QVERIFY(s.bar().isHidden());
        // Nothing left to fly: a stray confirm() sends nothing either.
        s.window.routes().confirm();
        QCOMPARE(s.link.sent.size(), 1);
    }

    void noRouteShowsWhyAndFliesNothing() {
        const QString why = QStringLiteral("the target lies in space the LiDAR has not seen");
        Station s(QStringLiteral("ERR state no route to (8.00, -2.00, 1.50): ") + why);
        s.daemon.route = false;
        s.click();
        QCOMPARE(s.link.sent, QStringList{QStringLiteral("PLAN 8.000 -2.000 1.500")});
        QVERIFY(s.window.statusBar()->currentMessage().contains(why));
        QCOMPARE(logEntries(s.window, why), 1);
        QVERIFY(!s.mapRoute());
        QVERIFY(s.bar().isHidden());
        QVERIFY(s.window.routes().plansRoutes());  // a refusal is no old daemon
    }

    void oldDaemonFallsBackToGotoForTheConnection() {
        Station s(QStringLiteral("ERR unknown unknown verb 'PLAN'"));
        s.daemon.route = false;
        s.click();
        QCOMPARE(s.link.sent, (QStringList{QStringLiteral("PLAN 8.000 -2.000 1.500"),
                                           QStringLiteral("GOTO 8.000 -2.000 1.500")}));
        QVERIFY(!s.window.routes().plansRoutes());
        // Said once, as information; not as a refusal.
        QCOMPARE(logEntries(s.window, QStringLiteral("refused")), 0);
        QCOMPARE(logEntries(s.window, QStringLiteral("does not plan routes")), 1);
        // Remembered: the next click is a plain GOTO.
        emit s.window.map()->waypointRequested(1.0, 2.0);
        QCOMPARE(s.link.sent.last(), QStringLiteral("GOTO 1.000 2.000 1.500"));
        QCOMPARE(s.link.sentVerb(QStringLiteral("PLAN")).size(), 1);
        // A new connection may be to a newer daemon: PLAN again.
        s.link.setConnected(false);
        s.link.setConnected(true);
        emit s.link.telemetryReceived(hovering());
        s.click();
        QCOMPARE(s.link.sentVerb(QStringLiteral("PLAN")).size(), 2);
    }

    void observerCannotConfirm() {
        Station s(kAround, kestrel::rllc::Role::Observer);
        s.click();
        QVERIFY(s.mapRoute());
        QVERIFY(!s.bar().isHidden());
        QVERIFY(!s.bar().flyButton()->isEnabled());
        QVERIFY(s.bar().flyButton()->toolTip().contains(QStringLiteral("pilot")));
        QTest::mouseClick(s.bar().flyButton(), Qt::LeftButton);
        s.window.routes().confirm();
        QCOMPARE(s.link.sentVerb(QStringLiteral("FOLLOW")).size(), 0);
        // A straight line is not flown for an observer either.
        s.daemon.plan_reply = kStraight;
        s.click();
        QCOMPARE(s.link.sentVerb(QStringLiteral("FOLLOW")).size(), 0);
        // Granted the seat: the offer may now be flown.
        emit s.link.roleChanged(kestrel::rllc::Role::Pilot);
        QVERIFY(s.bar().flyButton()->isEnabled());
        QTest::mouseClick(s.bar().flyButton(), Qt::LeftButton);
        QCOMPARE(s.link.sentVerb(QStringLiteral("FOLLOW")),
                 QStringList{QStringLiteral("FOLLOW 4")});
    }

    void anotherSessionsProposalShowsWithoutTheBar() {
        Station s(kAround);
        s.link.injectStream(routeLine(7, QStringLiteral("proposed")));
        QVERIFY(s.mapRoute());
        QCOMPARE(s.mapRoute()->id, std::uint64_t(7));
        QVERIFY(s.bar().isHidden());
        // Cancelled (replaced by a newer PLAN): removed.
        s.link.injectStream(routeLine(7, QStringLiteral("cancelled")));
        QVERIFY(!s.mapRoute());
        QVERIFY(s.link.sent.isEmpty());
    }

    void cancelledOfferClosesTheBar() {
        Station s(kAround);
        s.click();
        QVERIFY(!s.bar().isHidden());
        s.link.injectStream(routeLine(4, QStringLiteral("cancelled")));  // another PLAN replaced it
        QVERIFY(s.bar().isHidden());
        QVERIFY(!s.mapRoute());
    }

    void refusedFollowRemovesTheProposal() {
        Station s(kAround);
        s.click();
        s.link.responder = [](const QString&) {
            return QStringLiteral("ERR state route 4 is stale: planned 75 s ago; PLAN again");
        };
        QTest::mouseClick(s.bar().flyButton(), Qt::LeftButton);
        QCOMPARE(s.link.sent.last(), QStringLiteral("FOLLOW 4"));
        QVERIFY(!s.mapRoute());
        QVERIFY(s.window.statusBar()->currentMessage().contains(QStringLiteral("stale")));
    }

    void abandonedRouteWarnsThenGoes() {
        RecordingLink link;
        CommandSender sender(link);
        kestrel::widgets::MapView map;
        kestrel::widgets::RouteConfirmBar bar;
        RoutePlannerFeed feed(link, sender, map, bar, std::chrono::milliseconds(100));
        link.setConnected(true);
        link.injectStream(routeLine(5, QStringLiteral("flying")));
        link.injectStream(routeLine(5, QStringLiteral("abandoned")));
        QVERIFY(map.route());
        QCOMPARE(map.route()->style, Route::Style::Abandoned);
        QTRY_VERIFY_WITH_TIMEOUT(!map.route(), 2000);
        // Replaced at the next route before its time is up.
        link.injectStream(routeLine(6, QStringLiteral("flying")));
        link.injectStream(routeLine(6, QStringLiteral("abandoned")));
        link.injectStream(routeLine(7, QStringLiteral("flying")));
        QCOMPARE(map.route()->id, std::uint64_t(7));
        QTest::qWait(250);
        QVERIFY(map.route());  // the timer belonged to route 6
        // Disconnected: nothing stays on the map.
        link.setConnected(false);
        QVERIFY(!map.route());
    }

    void planAndFollowLines() {
        QCOMPARE(commands::plan(8, -2, 1.5), QStringLiteral("PLAN 8.000 -2.000 1.500"));
        QCOMPARE(commands::follow(12), QStringLiteral("FOLLOW 12"));
        QVERIFY(RoutePlannerFeed::isOldDaemonRefusal(QStringLiteral("PLAN 1 2 3"),
                                                     QStringLiteral("unknown")));
        QVERIFY(RoutePlannerFeed::isOldDaemonRefusal(QStringLiteral("PLAN 1 2 3"),
                                                     QStringLiteral("unsupported")));
        QVERIFY(!RoutePlannerFeed::isOldDaemonRefusal(QStringLiteral("PLAN 1 2 3"),
                                                      QStringLiteral("state")));
        QVERIFY(!RoutePlannerFeed::isOldDaemonRefusal(QStringLiteral("GOTO 1 2 3"),
                                                      QStringLiteral("unknown")));
    }
};

QTEST_MAIN(TestRoutePlanner)
#include "tst_route_planner.moc"
