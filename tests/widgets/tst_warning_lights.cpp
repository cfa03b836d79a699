// WarningLights: levels and counts, distinct colour/flash combinations, click emits the level and
// acknowledges, acknowledge stops flashing and keeps the count, Info lights nothing.
#include <QSignalSpy>
#include <QTest>
#include <set>

#include "kestrel/widgets/warning_lights.h"

using kestrel::widgets::MessageLevel;
using kestrel::widgets::WarningLights;

namespace {
// The colours a light shows over one full flash cycle (8 phases).
std::vector<QRgb> cycle(WarningLights& w, MessageLevel level) {
    std::vector<QRgb> seen;
    for (int k = 0; k < 8; ++k) {
        seen.push_back(w.currentColour(level).rgb());
        w.advancePhase();
    }
    return seen;
}
}  // namespace

class TestWarningLights : public QObject {
    Q_OBJECT
  private slots:
    void init() {
        w_ = std::make_unique<WarningLights>();
        w_->setFlashTimerEnabled(false);
        w_->resize(120, 150);
    }
    void cleanup() { w_.reset(); }

    void reportsCountAndFlash() {
        const QColor dark = w_->currentColour(MessageLevel::Warning);
        QVERIFY(!w_->report(MessageLevel::Info));
        QCOMPARE(w_->currentColour(MessageLevel::Warning), dark);
        QVERIFY(w_->report(MessageLevel::Warning));
        QVERIFY(w_->report(MessageLevel::Warning));
        QVERIFY(w_->report(MessageLevel::Error));
        QCOMPARE(w_->count(MessageLevel::Warning), 2);
        QCOMPARE(w_->count(MessageLevel::Error), 1);
        QCOMPARE(w_->count(MessageLevel::Fatal), 0);
        QVERIFY(w_->flashing(MessageLevel::Warning));
        QVERIFY(!w_->flashing(MessageLevel::Fatal));
        QCOMPARE(w_->currentColour(MessageLevel::Fatal), dark);
        QCOMPARE(w_->lightText(MessageLevel::Warning), QStringLiteral("Warning (2)"));
    }

    void uniqueColourFlashCombinations() {
        for (MessageLevel l : {MessageLevel::Warning, MessageLevel::Error, MessageLevel::Fatal}) {
            w_->report(l);
        }
        const auto warn = cycle(*w_, MessageLevel::Warning);
        const auto err = cycle(*w_, MessageLevel::Error);
        const auto fatal = cycle(*w_, MessageLevel::Fatal);
        QVERIFY(warn != err && err != fatal && warn != fatal);
        // Each flashes (two states per cycle); the lit colours differ between levels.
        QCOMPARE(std::set<QRgb>(warn.begin(), warn.end()).size(), size_t{2});
        QCOMPARE(std::set<QRgb>(err.begin(), err.end()).size(), size_t{2});
        QCOMPARE(std::set<QRgb>(fatal.begin(), fatal.end()).size(), size_t{2});
        QVERIFY(warn[0] != err[0]);
        // Rates differ: changes per cycle 2 (Warning), 4 (Error), 8 (Fatal).
        auto changes = [](const std::vector<QRgb>& v) {
            int n = 0;
            for (size_t k = 0; k < v.size(); ++k)
                n += v[k] != v[(k + 1) % v.size()];
            return n;
        };
        QCOMPARE(changes(warn), 2);
        QCOMPARE(changes(err), 4);
        QCOMPARE(changes(fatal), 8);
    }

    void acknowledgeStopsFlashingKeepsCount() {
        w_->report(MessageLevel::Error);
        w_->report(MessageLevel::Error);
        w_->acknowledge(MessageLevel::Error);
        QVERIFY(!w_->flashing(MessageLevel::Error));
        QCOMPARE(w_->count(MessageLevel::Error), 2);
        const auto steady = cycle(*w_, MessageLevel::Error);
        QCOMPARE(std::set<QRgb>(steady.begin(), steady.end()).size(), size_t{1});
        QVERIFY(QColor(steady[0]) != QColor(60, 60, 60));  // still lit, not dark
        w_->report(MessageLevel::Error);                   // a new one flashes again
        QVERIFY(w_->flashing(MessageLevel::Error));
        w_->reset();
        QCOMPARE(w_->count(MessageLevel::Error), 0);
    }

    void clickEmitsLevelAndAcknowledges() {
        QSignalSpy spy(w_.get(), &WarningLights::lightClicked);
        w_->report(MessageLevel::Fatal);
        w_->report(MessageLevel::Warning);
        QTest::mouseClick(w_.get(), Qt::LeftButton, {},
                          w_->lightRect(MessageLevel::Fatal).center());
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).value<MessageLevel>(), MessageLevel::Fatal);
        QVERIFY(!w_->flashing(MessageLevel::Fatal));
        QVERIFY(w_->flashing(MessageLevel::Warning));
        QTest::mouseClick(w_.get(), Qt::LeftButton, {},
                          w_->lightRect(MessageLevel::Warning).center());
        QCOMPARE(spy.at(1).at(0).value<MessageLevel>(), MessageLevel::Warning);
        QTest::mouseClick(w_.get(), Qt::LeftButton, {},
                          w_->lightRect(MessageLevel::Error).center());
        QCOMPARE(spy.count(), 3);  // a dark light still filters (shows none)
        QCOMPARE(spy.at(2).at(0).value<MessageLevel>(), MessageLevel::Error);
    }

    void timerDrivesThePhase() {
        w_->setFlashTimerEnabled(true);
        const int before = w_->phase();
        QTRY_VERIFY_WITH_TIMEOUT(w_->phase() != before, 2000);
    }

    void paintsTheLitColour() {
        w_->report(MessageLevel::Error);
        w_->acknowledge(MessageLevel::Error);
        const QImage img = w_->grab().toImage();
        QCOMPARE(QColor(img.pixel(w_->lightRect(MessageLevel::Error).center())),
                 w_->currentColour(MessageLevel::Error));
    }

  private:
    std::unique_ptr<WarningLights> w_;
};

QTEST_MAIN(TestWarningLights)
#include "tst_warning_lights.moc"
