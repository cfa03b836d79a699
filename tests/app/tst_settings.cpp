// Settings persist in QSettings across windows: message filters, language, splitters, gamepad
// deadzone/expo (invalid stored values fall back to the defaults). Offscreen, test-mode settings.
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

#include "kestrel/station/main_window.h"
#include "kestrel/station/pilot/gamepad_settings_dialog.h"
#include "kestrel/station/translations.h"
#include "kestrel/widgets/message_log_view.h"
#include "recording_link.h"

using namespace kestrel::station;

class TestSettings : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }
    void cleanupTestCase() { QSettings().clear(); }

    void filtersLanguageAndLayoutSurviveARestart() {
        QVariantMap filters;
        {
            RecordingLink link;
            MainWindow w(link, nullptr, {.gamepad = false});
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.messageLog()->setCurrentTab(
                kestrel::widgets::messageTabIndex(QStringLiteral("devices")));
            w.messageLog()->setSearchText(QStringLiteral("lidar"));
            w.messageLog()->setLevelShown(kestrel::widgets::MessageLevel::Info, false);
            filters = w.messageLog()->saveState();
            QVERIFY(w.setLanguage(QStringLiteral("fr")));
            w.close();  // closeEvent saves
        }
        QSettings settings;
        QVERIFY(settings.contains(QStringLiteral("window/vertical")));
        QVERIFY(settings.contains(QStringLiteral("window/geometry")));
        QCOMPARE(settings.value(QStringLiteral("ui/language")).toString(), QStringLiteral("fr"));
        {
            RecordingLink link;
            MainWindow w(link, nullptr, {.gamepad = false});
            QCOMPARE(w.messageLog()->saveState(), filters);
            QCOMPARE(w.messageLog()->currentTab(),
                     kestrel::widgets::messageTabIndex(QStringLiteral("devices")));
            QCOMPARE(w.translations().language(), QStringLiteral("fr"));
            QVERIFY(w.setLanguage(QStringLiteral("en")));
        }
        // A stored language that does not exist falls back to English.
        settings.setValue(QStringLiteral("ui/language"), QStringLiteral("tlh"));
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        QCOMPARE(w.translations().language(), QStringLiteral("en"));
    }

    void filterChangesAreSavedAtOnce() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        w.messageLog()->setSearchText(QStringLiteral("sonar"));
        // No close: a crash must not lose the operator's filter.
        QCOMPARE(QSettings()
                     .value(QStringLiteral("messages/filters"))
                     .toMap()
                     .value(QStringLiteral("search"))
                     .toString(),
                 QStringLiteral("sonar"));
    }

    void gamepadShaping() {
        saveShaping({0.2, 0.6});
        QCOMPARE(loadShaping().deadzone, 0.2);
        QCOMPARE(loadShaping().expo, 0.6);
        QSettings().setValue(QStringLiteral("gamepad/deadzone"), 0.9);  // out of range
        QCOMPARE(loadShaping().deadzone, StickShapingConfig{}.deadzone);
        QCOMPARE(loadShaping().expo, StickShapingConfig{}.expo);
    }
};

QTEST_MAIN(TestSettings)
#include "tst_settings.moc"
