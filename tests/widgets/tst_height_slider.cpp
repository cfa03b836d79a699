// HeightSlider: target shown, propose by drag or typing, confirm (Enter / button), cancel (Esc),
// limits clamp, bad limits rejected.
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "kestrel/widgets/height_slider.h"

using kestrel::widgets::HeightSlider;

class TestHeightSlider : public QObject {
    Q_OBJECT
  private slots:
    void init() {
        s_ = std::make_unique<HeightSlider>();
        s_->resize(120, 300);
        QVERIFY(s_->setLimits(0.0, 3.0));
        s_->show();
        QVERIFY(QTest::qWaitForWindowExposed(s_.get()));
    }
    void cleanup() { s_.reset(); }

    void showsHeightAndTarget() {
        s_->setHeight(1.16);
        s_->setTarget(1.5);
        QCOMPARE(s_->height(), 1.16);
        QCOMPARE(s_->target(), std::optional<double>(1.5));
        QVERIFY(!s_->proposal());
        QCOMPARE(s_->spinBox()->value(), 1.5);
        // The orange target marker is drawn at the target's height on the scale.
        const QImage img = s_->scale()->grab().toImage();
        // (The 2 px line covers at least one whole pixel row within ±1 of its centre.)
        const QPoint at = s_->scalePointFor(1.5).toPoint();
        bool orange = false;
        for (int dy = -1; dy <= 1; ++dy) {
            orange |= QColor(img.pixel(at + QPoint(0, dy))) == HeightSlider::kTargetColour;
        }
        QVERIFY(orange);
        const QPoint far = s_->scalePointFor(0.5).toPoint();
        QVERIFY(QColor(img.pixel(far)) != HeightSlider::kTargetColour);
        // Higher heights are higher on screen.
        QVERIFY(s_->scalePointFor(2.0).y() < s_->scalePointFor(1.0).y());
    }

    void dragThenConfirmWithEnter() {
        QSignalSpy spy(s_.get(), &HeightSlider::targetHeightRequested);
        const QPoint from = s_->scalePointFor(1.0).toPoint();
        const QPoint to = s_->scalePointFor(2.0).toPoint();
        QTest::mousePress(s_->scale(), Qt::LeftButton, {}, from);
        QTest::mouseMove(s_->scale(), to);
        QTest::mouseRelease(s_->scale(), Qt::LeftButton, {}, to);
        QVERIFY(s_->proposal());
        QCOMPARE_LE(std::abs(*s_->proposal() - s_->heightAtScaleY(to.y())), 1e-9);
        QCOMPARE_LE(std::abs(*s_->proposal() - 2.0), 0.02);  // within a pixel
        QCOMPARE(spy.count(), 0);                            // nothing sent before confirmation
        QTest::keyClick(s_->scale(), Qt::Key_Return);
        QCOMPARE(spy.count(), 1);
        QCOMPARE_LE(std::abs(spy.at(0).at(0).toDouble() - 2.0), 0.02);
        QVERIFY(!s_->proposal());
    }

    void typeThenConfirmWithEnterInTheSpinBox() {
        QSignalSpy spy(s_.get(), &HeightSlider::targetHeightRequested);
        QLineEdit* edit = s_->spinBox()->findChild<QLineEdit*>();
        QVERIFY(edit);
        edit->selectAll();
        QTest::keyClicks(edit, "2.35");
        QTest::keyClick(s_->spinBox(), Qt::Key_Enter);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toDouble(), 2.35);
    }

    void confirmButton() {
        QSignalSpy spy(s_.get(), &HeightSlider::targetHeightRequested);
        QVERIFY(!s_->confirmButton()->isEnabled());
        s_->propose(0.75);
        QVERIFY(s_->confirmButton()->isEnabled());
        QTest::mouseClick(s_->confirmButton(), Qt::LeftButton);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toDouble(), 0.75);
        QVERIFY(!s_->confirmButton()->isEnabled());
    }

    void escapeCancels() {
        QSignalSpy spy(s_.get(), &HeightSlider::targetHeightRequested);
        s_->setTarget(1.0);
        s_->propose(2.5);
        QTest::keyClick(s_->spinBox(), Qt::Key_Escape);
        QVERIFY(!s_->proposal());
        QCOMPARE(s_->spinBox()->value(), 1.0);  // back to the shown target
        QTest::keyClick(s_->scale(), Qt::Key_Return);
        QCOMPARE(spy.count(), 0);
    }

    void limitsClamp() {
        QSignalSpy spy(s_.get(), &HeightSlider::targetHeightRequested);
        QVERIFY(s_->setLimits(0.5, 2.0));
        s_->propose(5.0);
        QCOMPARE(*s_->proposal(), 2.0);
        s_->propose(-1.0);
        QCOMPARE(*s_->proposal(), 0.5);
        // A drag past the top of the scale stops at the maximum.
        QTest::mousePress(s_->scale(), Qt::LeftButton, {}, QPoint(s_->scale()->width() / 2, 1));
        QTest::mouseRelease(s_->scale(), Qt::LeftButton, {}, QPoint(s_->scale()->width() / 2, 1));
        QCOMPARE(*s_->proposal(), 2.0);
        s_->confirm();
        QCOMPARE(spy.at(0).at(0).toDouble(), 2.0);
        QCOMPARE(s_->spinBox()->maximum(), 2.0);
    }

    void badLimitsRejected() {
        QVERIFY(!s_->setLimits(2.0, 1.0));
        QVERIFY(!s_->setLimits(1.0, 1.0));
        QVERIFY(!s_->setLimits(0.0, std::nan("")));
        QCOMPARE(s_->minimum(), 0.0);
        QCOMPARE(s_->maximum(), 3.0);
    }

  private:
    std::unique_ptr<HeightSlider> s_;
};

QTEST_MAIN(TestHeightSlider)
#include "tst_height_slider.moc"
