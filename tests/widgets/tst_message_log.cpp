// MessageLogModel and MessageLogFilter: rows, counts, level/source/text filters, bounds, copy.
#include <QItemSelectionModel>
#include <QTabBar>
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

    void tabMappingTable() {
        const auto& tabs = messageTabs();
        QStringList ids;
        for (const auto& t : tabs)
            ids << t.id;
        QCOMPARE(ids, (QStringList{"general", "warnings", "errors", "fatals", "safety", "server",
                                   "broadcaster", "devices", "target", "rllc"}));
        const auto& safety = tabs[static_cast<std::size_t>(messageTabIndex("safety"))];
        QVERIFY(tabAccepts(safety, MessageLevel::Info, QStringLiteral("checklist")));
        QVERIFY(!tabAccepts(safety, MessageLevel::Fatal, QStringLiteral("Server")));
        const auto& warnings = tabs[static_cast<std::size_t>(messageTabIndex("warnings"))];
        QVERIFY(tabAccepts(warnings, MessageLevel::Warning, QStringLiteral("Anything")));
        QVERIFY(!tabAccepts(warnings, MessageLevel::Error, QStringLiteral("Anything")));
        QCOMPARE(messageTabForLevel(MessageLevel::Fatal), messageTabIndex("fatals"));
        QCOMPARE(messageTabIndex("nope"), -1);
    }

    void filterPerTab() {
        MessageLogModel m;
        fill(m);
        m.append({QDateTime::currentDateTime(), MessageLevel::Error, QStringLiteral("RLLC"),
                  QStringLiteral("TAKEOFF refused: unsupported")});
        MessageLogFilter f;
        f.setSourceModel(&m);
        const std::pair<const char*, int> expected[] = {
            {"general", 6}, {"warnings", 1},    {"errors", 2},  {"fatals", 1}, {"safety", 2},
            {"server", 2},  {"broadcaster", 0}, {"devices", 1}, {"target", 0}, {"rllc", 1}};
        for (const auto& [id, rows] : expected) {
            f.setTab(messageTabIndex(QString::fromLatin1(id)));
            QVERIFY2(f.rowCount() == rows, id);
        }
        // Tabs combine with the other filters.
        f.setTab(messageTabIndex("safety"));
        f.setText(QStringLiteral("motor"));
        QCOMPARE(f.rowCount(), 1);
        f.setTab(99);  // out of range = General
        QCOMPARE(f.tab(), 0);
    }

    void viewTabCountsFollowTheBoundedModel() {
        MessageLogView view;
        fill(*view.model());
        QCOMPARE(view.tabCount(messageTabIndex("safety")), 2);
        QCOMPARE(view.tabCount(messageTabIndex("general")), 5);
        QVERIFY(view.tabBar()->tabText(messageTabIndex("safety")).contains(QStringLiteral("(2)")));
        view.setCurrentTab(messageTabIndex("errors"));
        QCOMPARE(view.filter()->rowCount(), 1);
        view.model()->clear();
        QCOMPARE(view.tabCount(messageTabIndex("safety")), 0);

        // A bounded model: counts drop with the rows that age out.
        MessageLogView small(nullptr, 3);
        for (int i = 0; i < 10; ++i)
            small.addMessage(MessageLevel::Warning, QStringLiteral("Safety"), QString::number(i));
        small.addMessage(MessageLevel::Info, QStringLiteral("Server"), QStringLiteral("x"));
        QCOMPARE(small.tabCount(messageTabIndex("safety")), 2);
        QCOMPARE(small.tabCount(messageTabIndex("warnings")), 2);
        QCOMPARE(small.tabCount(messageTabIndex("server")), 1);
        QCOMPARE(small.tabCount(messageTabIndex("general")), 3);
    }

    void showLevelSelectsTabAndHighlights() {
        MessageLogView view;
        fill(*view.model());
        view.addMessage(MessageLevel::Warning, QStringLiteral("Gamepad"), QStringLiteral("gone"));
        view.setSourceFilter(QStringLiteral("Server"));
        view.setSearchText(QStringLiteral("port"));
        view.setLevelShown(MessageLevel::Warning, false);
        QCOMPARE(view.showLevel(MessageLevel::Warning), 2);
        QCOMPARE(view.currentTab(), messageTabIndex("warnings"));
        QCOMPARE(view.filter()->rowCount(), 2);
        QCOMPARE(view.table()->selectionModel()->selectedRows().size(), 2);
        QVERIFY(view.selectedText().contains(QStringLiteral("gone")));
        QCOMPARE(view.showLevel(MessageLevel::Fatal), 1);
        QCOMPARE(view.table()->selectionModel()->selectedRows().size(), 1);
    }

    void stateRoundTrips() {
        MessageLogView a;
        fill(*a.model());
        a.setCurrentTab(messageTabIndex("safety"));
        a.setSourceFilter(QStringLiteral("Safety"));
        a.setSearchText(QStringLiteral("battery"));
        a.setLevelShown(MessageLevel::Info, false);
        const QVariantMap state = a.saveState();
        QCOMPARE(state.value("tab").toString(), QStringLiteral("safety"));

        MessageLogView b;  // empty: the remembered source has not spoken yet
        b.restoreState(state);
        QCOMPARE(b.saveState(), state);
        fill(*b.model());
        QCOMPARE(b.filter()->rowCount(), 1);
        QCOMPARE(b.filter()->source(), QStringLiteral("Safety"));

        MessageLogView c;  // invalid values keep the defaults
        c.restoreState({{"tab", "bogus"}, {"levels", 99}});
        QCOMPARE(c.currentTab(), 0);
        QVERIFY(c.filter()->levelEnabled(MessageLevel::Info));
    }
};

QTEST_MAIN(TestMessageLog)
#include "tst_message_log.moc"
