// MainWindow over a TcpLink to the in-process RLLC server: the console shows the handshake and
// the replies to typed commands, the log shows server messages, title and indicator the role.
#include <QLineEdit>
#include <QStandardPaths>
#include <QTest>

#include "kestrel/protocol/verbs.h"
#include "kestrel/station/link/tcp_link.h"
#include "kestrel/station/main_window.h"
#include "kestrel/station/pilot/telemetry_panel.h"
#include "kestrel/widgets/connection_indicator.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/rllc_console.h"
#include "rllc_test_server.h"

using namespace kestrel::station;

class TestMainWindow : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void completionVerbsAreTheClientVerbsOfTheTable() {
        const QStringList verbs = MainWindow::consoleVerbs();
        QVERIFY(verbs.contains(QStringLiteral("PING")));
        QVERIFY(verbs.contains(QStringLiteral("STATUS")));
        QVERIFY(!verbs.contains(QStringLiteral("TEL")));   // server → client
        QVERIFY(!verbs.contains(QStringLiteral("AUTH")));  // handshake only
        for (const QString& v : verbs)
            QVERIFY(kestrel::rllc::findVerb(v.toStdString()));
    }

    void consoleHintsComeFromTheVerbTable() {
        const QHash<QString, QString> hints = MainWindow::verbHints();
        // GOTO's optional mode (RLLC.md §5.2.1: `around`) shows as an optional field.
        QCOMPARE(hints.value(QStringLiteral("GOTO")),
                 QStringLiteral("GOTO <x:m> <y:m> <z:m> [<mode>] — fly to a world position "
                                "(straight, or around obstacles)"));
        QVERIFY(hints.value(QStringLiteral("PLAN")).startsWith(QStringLiteral("PLAN <x:m> <y:m>")));
        QCOMPARE(hints.value(QStringLiteral("VEL")).section(QStringLiteral(" — "), 0, 0),
                 QStringLiteral("VEL <vx:m/s> <vy:m/s> <vz:m/s> <yawrate:deg/s>"));
        QVERIFY(hints.value(QStringLiteral("PING")).startsWith(QStringLiteral("PING [<token>]")));
        QCOMPARE(hints.size(), MainWindow::consoleVerbs().size());
        TcpLink link;
        MainWindow window(link);
        window.console()->commandLine()->setText(QStringLiteral("rotate "));
        QVERIFY(window.console()->currentHint().startsWith(QStringLiteral("ROTATE <dyaw:deg>")));
    }

    void showsLinkTraffic() {
        RllcTestServer server("key");
        TcpLink link;
        MainWindow window(link);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.windowTitle().contains(QStringLiteral("not connected")));
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("key")});
        QTRY_COMPARE_WITH_TIMEOUT(window.indicator()->text(), QStringLiteral("Connected as pilot"),
                                  5000);
        QVERIFY(window.windowTitle().contains(QStringLiteral("pilot")));
        auto* console = window.console();
        QTRY_VERIFY_WITH_TIMEOUT(console->hiddenTelemetryCount() == 1, 5000);
        QVERIFY(console->visibleText().contains(QStringLiteral(" RX HELLO RLLC/1")));
        QVERIFY(console->visibleText().contains(QStringLiteral(" TX AUTH ")));
        QVERIFY(console->visibleText().contains(QStringLiteral(" RX OK pilot")));
        QTRY_COMPARE_WITH_TIMEOUT(window.telemetry()->valueText(QStringLiteral("mode")),
                                  QStringLiteral("landed"), 5000);
        auto* model = window.messageLog()->model();
        QTRY_VERIFY_WITH_TIMEOUT(model->rowCount() >= 1, 5000);
        bool from_server = false;
        for (int r = 0; r < model->rowCount(); ++r)
            from_server |= model->entry(r).source == "Server";
        QVERIFY(from_server);

        // A typed command goes out verbatim and its reply shows.
        console->commandLine()->setText(QStringLiteral("PING 42"));
        QTest::keyClick(console->commandLine(), Qt::Key_Return);
        QVERIFY(console->visibleText().contains(QStringLiteral(" TX PING 42")));
        QTRY_VERIFY_WITH_TIMEOUT(console->visibleText().contains(QStringLiteral(" RX PONG 42")),
                                 5000);

        // Lost link: the indicator says so, the command is not sent and the console says why.
        link.close();
        QCOMPARE(window.indicator()->state(),
                 kestrel::widgets::ConnectionIndicator::State::Disconnected);
        console->commandLine()->setText(QStringLiteral("PING 43"));
        QTest::keyClick(console->commandLine(), Qt::Key_Return);
        QVERIFY(console->visibleText().contains(QStringLiteral("PING 43 not sent: not connected")));
    }

    void wrongKeyShowsReason() {
        RllcTestServer server("key");
        TcpLink link;
        MainWindow window(link);
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("nope")});
        QTRY_COMPARE_WITH_TIMEOUT(window.indicator()->state(),
                                  kestrel::widgets::ConnectionIndicator::State::Failed, 5000);
        QVERIFY(window.indicator()->text().startsWith(QStringLiteral("Failed: ")));
        QVERIFY(window.indicator()->text().contains(QStringLiteral("reconnecting in")));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
