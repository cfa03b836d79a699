// MessageLogModel and MessageLogFilter: rows, counts, level/source/text filters, bounds, copy.
#include <QItemSelectionModel>
#include <QTableView>
#include <QTest>

#include "kestrel/widgets/message_log_filter.h"
#include "kestrel/widgets/message_log_model.h"
#include "kestrel/widgets/message_log_view.h"

using namespace kestrel::widgets;

namespace {
void fill(MessageLogModel& m) {
    const QDateTime t(QDate(2024, 5, 1), QTime(10, 0, 0));
    m.append({t, MessageLevel::Info, QStringLiteral("Server"), QStringLiteral("Start-Up")});
    m.append({t, MessageLevel::Info, QStringLiteral("Server"),
              QStringLiteral("Server Started on port 1300")});
    m.append({t, MessageLevel::Warning, QStringLiteral("Safety"), QStringLiteral("battery low")});
    m.append({t, MessageLevel::Error, QStringLiteral("Devices"), QStringLiteral("LiDAR timeout")});
    m.append({t, MessageLevel::Fatal, QStringLiteral("Safety"), QStringLiteral("motor failure")});
}
}  // namespace

class TestMessageLog : public QObject {
    Q_OBJECT
  private slots:
    void modelColumnsAndCounts() {
        MessageLogModel m;
        fill(m);
        QCOMPARE(m.rowCount(), 5);
        QCOMPARE(m.columnCount(), 4);
        QCOMPARE(m.index(1, MessageLogModel::TimeColumn).data().toString(),
                 QStringLiteral("10:00:00.000"));
        QCOMPARE(m.index(2, MessageLogModel::LevelColumn).data().toString(),
                 QStringLiteral("warning"));
        QCOMPARE(m.index(3, MessageLogModel::SourceColumn).data().toString(),
                 QStringLiteral("Devices"));
        QCOMPARE(m.index(4, MessageLogModel::TextColumn).data().toString(),
                 QStringLiteral("motor failure"));
        QCOMPARE(m.count(MessageLevel::Info), 2);
        QCOMPARE(m.count(MessageLevel::Warning), 1);
        QCOMPARE(m.count(MessageLevel::Error), 1);
        QCOMPARE(m.count(MessageLevel::Fatal), 1);
        QCOMPARE(m.sources(), (QStringList{"Devices", "Safety", "Server"}));
    }

    void levelNames() {
        QCOMPARE(levelFromName(QStringLiteral("WARNING")), MessageLevel::Warning);
        QVERIFY(!levelFromName(QStringLiteral("debug")));
    }

    void levelFilters() {
        MessageLogModel m;
        fill(m);
        MessageLogFilter f;
        f.setSourceModel(&m);
        QCOMPARE(f.rowCount(), 5);
        f.setMinimumLevel(MessageLevel::Error);
        QCOMPARE(f.rowCount(), 2);
        f.setMinimumLevel(MessageLevel::Info);
        f.setLevelEnabled(MessageLevel::Info, false);
        f.setLevelEnabled(MessageLevel::Fatal, false);
        QCOMPARE(f.rowCount(), 2);
        QCOMPARE(f.index(0, MessageLogModel::TextColumn).data().toString(),
                 QStringLiteral("battery low"));
        QVERIFY(!f.levelEnabled(MessageLevel::Info));
        QVERIFY(f.levelEnabled(MessageLevel::Warning));
    }

    void sourceAndTextFilters() {
        MessageLogModel m;
        fill(m);
        MessageLogFilter f;
        f.setSourceModel(&m);
        f.setSource(QStringLiteral("safety"));  // case-insensitive, exact
        QCOMPARE(f.rowCount(), 2);
        f.setText(QStringLiteral("MOTOR"));
        QCOMPARE(f.rowCount(), 1);
        f.setSource(QString());
        f.setText(QStringLiteral("port 1300"));
        QCOMPARE(f.rowCount(), 1);
        f.setText(QStringLiteral("nothing like this"));
        QCOMPARE(f.rowCount(), 0);
        f.setText(QString());
        f.setSource(QStringLiteral("Saf"));  // not a prefix match
        QCOMPARE(f.rowCount(), 0);
    }

    void newRowsRespectFilter() {
        MessageLogModel m;
        MessageLogFilter f;
        f.setSourceModel(&m);
        f.setMinimumLevel(MessageLevel::Warning);
        fill(m);
        m.append({QDateTime::currentDateTime(), MessageLevel::Info, QStringLiteral("Sim"),
                  QStringLiteral("tick")});
        QCOMPARE(f.rowCount(), 3);
    }

    void modelIsBounded() {
        MessageLogModel m(nullptr, 10);
        for (int i = 0; i < 25; ++i) {
            m.append({QDateTime::currentDateTime(),
                      i % 2 ? MessageLevel::Warning : MessageLevel::Info, QStringLiteral("S"),
                      QString::number(i)});
        }
        QCOMPARE(m.rowCount(), 10);
        QCOMPARE(m.entry(0).text, QStringLiteral("15"));
        QCOMPARE(m.count(MessageLevel::Info) + m.count(MessageLevel::Warning), 10);
        QCOMPARE(m.count(MessageLevel::Warning), 5);
    }

    void viewCountsAndCopy() {
        MessageLogView view;
        fill(*view.model());
        QVERIFY(
            view.countsText().startsWith(QStringLiteral("Info 2 · Warning 1 · Error 1 · Fatal 1")));
        view.filter()->setSource(QStringLiteral("Server"));
        QVERIFY(view.countsText().endsWith(QStringLiteral("showing 2 of 5")));
        view.table()->selectAll();
        QCOMPARE(view.selectedText(),
                 QStringLiteral("10:00:00.000\tinfo\tServer\tStart-Up\n"
                                "10:00:00.000\tinfo\tServer\tServer Started on port 1300"));
    }
};

QTEST_MAIN(TestMessageLog)
#include "tst_message_log.moc"
