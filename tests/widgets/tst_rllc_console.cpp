// RllcConsole: lines shown with time and direction, history, completion, TEL hiding, bounds.
#include <QAbstractItemView>
#include <QCompleter>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>

#include "kestrel/widgets/rllc_console.h"

using kestrel::widgets::RllcConsole;
using Dir = RllcConsole::Direction;

class TestRllcConsole : public QObject {
    Q_OBJECT
  private slots:
    void appendShowsTimeDirectionAndText() {
        RllcConsole console;
        const QDateTime t(QDate(2024, 5, 1), QTime(12, 34, 56, 789));
        console.appendLine(Dir::Tx, QStringLiteral("PING 7"), t);
        console.appendLine(Dir::Rx, QStringLiteral("PONG 7"), t);
        QCOMPARE(console.visibleText(),
                 QStringLiteral("12:34:56.789 TX PING 7\n12:34:56.789 RX PONG 7"));
        QCOMPARE(console.lineCount(), 2);
    }

    void historyUpDown() {
        RllcConsole console;
        QSignalSpy spy(&console, &RllcConsole::commandEntered);
        QLineEdit* line = console.commandLine();
        for (const char* cmd : {"PING 1", "STATUS", "PING 3"}) {
            line->setText(QString::fromLatin1(cmd));
            QTest::keyClick(line, Qt::Key_Return);
        }
        QCOMPARE(spy.count(), 3);
        QCOMPARE(spy.at(1).at(0).toString(), QStringLiteral("STATUS"));
        QVERIFY(line->text().isEmpty());
        line->setText(QStringLiteral("draft"));
        QTest::keyClick(line, Qt::Key_Up);
        QCOMPARE(line->text(), QStringLiteral("PING 3"));
        QTest::keyClick(line, Qt::Key_Up);
        QCOMPARE(line->text(), QStringLiteral("STATUS"));
        QTest::keyClick(line, Qt::Key_Up);
        QTest::keyClick(line, Qt::Key_Up);  // stays at the oldest
        QCOMPARE(line->text(), QStringLiteral("PING 1"));
        QTest::keyClick(line, Qt::Key_Down);
        QCOMPARE(line->text(), QStringLiteral("STATUS"));
        QTest::keyClick(line, Qt::Key_Down);
        QTest::keyClick(line, Qt::Key_Down);
        QCOMPARE(line->text(), QStringLiteral("draft"));  // back to what was being typed
        // Re-sending from history sends the recalled text and keeps one entry per repeat.
        QTest::keyClick(line, Qt::Key_Up);
        QTest::keyClick(line, Qt::Key_Return);
        QCOMPARE(spy.last().at(0).toString(), QStringLiteral("PING 3"));
        QCOMPARE(console.history().size(), 3);
    }

    void emptyCommandIsNotSent() {
        RllcConsole console;
        QSignalSpy spy(&console, &RllcConsole::commandEntered);
        console.commandLine()->setText(QStringLiteral("   "));
        QTest::keyClick(console.commandLine(), Qt::Key_Return);
        QCOMPARE(spy.count(), 0);
    }

    void completionOffersGotoForGo() {
        RllcConsole console;
        console.setVerbs({QStringLiteral("GOTO"), QStringLiteral("LAND"), QStringLiteral("PING"),
                          QStringLiteral("STATUS")});
        console.show();
        QVERIFY(QTest::qWaitForWindowExposed(&console));
        console.commandLine()->setFocus();
        QTest::keyClicks(console.commandLine(), QStringLiteral("go"));
        QCompleter* c = console.completer();
        QCOMPARE(c->completionPrefix(), QStringLiteral("go"));
        QCOMPARE(c->completionCount(), 1);
        QCOMPARE(c->currentCompletion(), QStringLiteral("GOTO"));
        QTRY_VERIFY(c->popup()->isVisible());
        c->setCompletionPrefix(QStringLiteral("x"));
        QCOMPARE(c->completionCount(), 0);
    }

    void argumentHintFollowsTheTypedVerb() {
        RllcConsole console;
        console.setVerbs({QStringLiteral("GOTO"), QStringLiteral("PING")});
        console.setVerbHints({{QStringLiteral("GOTO"), QStringLiteral("GOTO <x:m> <y:m> <z:m>")}});
        QCOMPARE(console.currentHint(), QString());
        console.commandLine()->setText(QStringLiteral("goto 1 2"));
        QCOMPARE(console.currentHint(), QStringLiteral("GOTO <x:m> <y:m> <z:m>"));
        QCOMPARE(console.commandLine()->toolTip(), console.currentHint());
        console.commandLine()->setText(QStringLiteral("GOTOX"));
        QCOMPARE(console.currentHint(), QString());
        console.commandLine()->setText(QStringLiteral("PING"));  // a verb without a hint
        QCOMPARE(console.currentHint(), QString());
        // The completion popup's entries carry the synopsis as their tooltip.
        const QModelIndex first = console.completer()->model()->index(0, 0);
        QCOMPARE(first.data(Qt::ToolTipRole).toString(), QStringLiteral("GOTO <x:m> <y:m> <z:m>"));
    }

    void telemetryHiddenByDefaultAndCounted() {
        RllcConsole console;
        QVERIFY(!console.showTelemetry());
        console.appendLine(Dir::Rx, QStringLiteral("HELLO RLLC/1 test"));
        for (int i = 0; i < 3; ++i)
            console.appendLine(Dir::Rx, QStringLiteral("TEL t=%1").arg(i));
        console.appendLine(Dir::Rx, QStringLiteral("TELEPORT is not telemetry"));
        QCOMPARE(console.hiddenTelemetryCount(), 3);
        QCOMPARE(console.lineCount(), 5);
        QVERIFY(!console.visibleText().contains(QStringLiteral("RX TEL ")));
        QVERIFY(console.visibleText().contains(QStringLiteral("TELEPORT")));
        console.setShowTelemetry(true);
        QCOMPARE(console.hiddenTelemetryCount(), 0);
        QVERIFY(console.visibleText().contains(QStringLiteral("RX TEL t=0")));
        QVERIFY(console.visibleText().contains(QStringLiteral("RX TEL t=2")));
        console.setShowTelemetry(false);
        QCOMPARE(console.hiddenTelemetryCount(), 3);
    }

    void historyIsBounded() {
        RllcConsole console(nullptr, 100);
        console.setShowTelemetry(true);
        for (int i = 0; i < 250; ++i)
            console.appendLine(Dir::Rx, QStringLiteral("MSG %1").arg(i));
        QCOMPARE(console.lineCount(), 100);
        const QStringList shown = console.visibleText().split(QLatin1Char('\n'));
        QCOMPARE(shown.size(), 100);
        QVERIFY(shown.first().endsWith(QStringLiteral("MSG 150")));
        QVERIFY(shown.last().endsWith(QStringLiteral("MSG 249")));
        // Hidden TEL lines ageing out of the history leave the count.
        console.setShowTelemetry(false);
        for (int i = 0; i < 150; ++i)
            console.appendLine(Dir::Rx, QStringLiteral("TEL t=%1").arg(i));
        QCOMPARE(console.lineCount(), 100);
        QCOMPARE(console.hiddenTelemetryCount(), 100);
    }

    void followTailUntickedKeepsPosition() {
        RllcConsole console;
        console.resize(400, 200);
        console.show();
        QVERIFY(QTest::qWaitForWindowExposed(&console));
        for (int i = 0; i < 200; ++i)
            console.appendLine(Dir::Rx, QStringLiteral("PONG %1").arg(i));
        QVERIFY(console.followTail());
        auto* bar = console.view()->verticalScrollBar();
        QCOMPARE(bar->value(), bar->maximum());
        bar->setValue(0);  // the operator scrolls up
        QVERIFY(!console.followTail());
        console.appendLine(Dir::Rx, QStringLiteral("PONG new"));
        QCOMPARE(bar->value(), 0);
        console.setFollowTail(true);
        QCOMPARE(bar->value(), bar->maximum());
    }
};

QTEST_MAIN(TestRllcConsole)
#include "tst_rllc_console.moc"
