// ArtificialHorizon by pixel probes at known attitudes: level, roll ±30° (right wing down → the
// ground rises on the right), pitch ±10° (nose up → the horizon moves down by 10·ppd), heading.
#include <QImage>
#include <QTest>

#include "kestrel/widgets/artificial_horizon.h"

using kestrel::widgets::ArtificialHorizon;

namespace {
bool isSky(QRgb c) {
    return QColor(c) == ArtificialHorizon::kSky;
}
bool isGround(QRgb c) {
    return QColor(c) == ArtificialHorizon::kGround;
}

struct Probe {
    QImage image;
    QPointF c;
    double r, ppd;
    QRgb at(double dx, double dy) const {
        return image.pixel(static_cast<int>(std::lround(c.x() + dx)),
                           static_cast<int>(std::lround(c.y() + dy)));
    }
};

Probe render(ArtificialHorizon& h, double roll, double pitch, double yaw = 0) {
    h.setAttitude(roll, pitch, yaw);
    return {h.grab().toImage().convertToFormat(QImage::Format_RGB32), h.dialCentre(),
            h.dialRadius(), h.pixelsPerDegree()};
}
}  // namespace

class TestArtificialHorizon : public QObject {
    Q_OBJECT
  private slots:
    void init() { h_.resize(240, 240); }

    void level() {
        const Probe p = render(h_, 0, 0);
        QCOMPARE(p.ppd, p.r / 25.0);
        // Away from the ladder (±0.22 R) and the wings (y = 0): sky above, ground below.
        for (double dx : {-0.6, 0.6}) {
            QVERIFY(isSky(p.at(dx * p.r, -0.2 * p.r)));
            QVERIFY(isGround(p.at(dx * p.r, 0.2 * p.r)));
        }
        QVERIFY(isSky(p.at(0, -0.5 * p.r + 3)));  // between ladder rungs (10° = 0.4 R, 15° = 0.6 R)
        QVERIFY(isGround(p.at(0.3 * p.r, 0.5 * p.r)));
    }

    void rollRightWingDown() {
        const Probe p = render(h_, 30, 0);
        // Horizon turned anticlockwise by 30°: at dx = ±0.6 R it lies at ∓0.6 R·tan30 ≈ ∓0.35 R.
        QVERIFY(isGround(p.at(0.6 * p.r, -0.2 * p.r)));  // right side: ground where level had sky
        QVERIFY(isSky(p.at(-0.6 * p.r, 0.2 * p.r)));     // left side: sky where level had ground
        QVERIFY(isSky(p.at(0.6 * p.r, -0.45 * p.r)));    // above the tilted line still sky
        QVERIFY(isGround(p.at(-0.6 * p.r, 0.45 * p.r)));
        const Probe q = render(h_, -30, 0);  // left wing down: mirror image
        QVERIFY(isSky(q.at(0.6 * q.r, 0.2 * q.r)));
        QVERIFY(isGround(q.at(-0.6 * q.r, -0.2 * q.r)));
    }

    void pitchMovesTheHorizon() {
        // Nose up 10°: the horizon line sits 10·ppd below the centre, so a probe 5° below the
        // centre shows sky instead of ground, one 13° below still ground.
        const Probe up = render(h_, 0, 10);
        QVERIFY(isSky(up.at(0.6 * up.r, 5 * up.ppd)));
        QVERIFY(isGround(up.at(0.6 * up.r, 13 * up.ppd)));
        const Probe level = render(h_, 0, 0);
        QVERIFY(isGround(level.at(0.6 * level.r, 5 * level.ppd)));
        // Nose down 10°: the mirror.
        const Probe down = render(h_, 0, -10);
        QVERIFY(isGround(down.at(0.6 * down.r, -5 * down.ppd)));
        QVERIFY(isSky(down.at(0.6 * down.r, -13 * down.ppd)));
    }

    void headingReadout() {
        h_.setAttitude(0, 0, 45);
        QCOMPARE(h_.headingText(), QStringLiteral("045°"));
        h_.setAttitude(0, 0, -90);
        QCOMPARE(h_.headingText(), QStringLiteral("270°"));
        h_.setAttitude(0, 0, 359.7);
        QCOMPARE(h_.headingText(), QStringLiteral("000°"));
    }

    void wrapsClampsAndIgnoresNan() {
        h_.setAttitude(190, 120, 0);
        QCOMPARE(h_.roll(), -170.0);
        QCOMPARE(h_.pitch(), 90.0);
        h_.setAttitude(std::nan(""), 0, 0);
        QCOMPARE(h_.roll(), -170.0);  // unchanged
    }

  private:
    ArtificialHorizon h_;
};

QTEST_MAIN(TestArtificialHorizon)
#include "tst_artificial_horizon.moc"
