// MapTransform: world ↔ screen round trips under zoom + pan + rotation, the documented axes,
// zoomAt's fixed point, heading-up, panning and bad input. No display needed.
#include <QTest>
#include <cmath>
#include <numbers>

#include "kestrel/widgets/height_colour_ramp.h"
#include "kestrel/widgets/map_transform.h"

using kestrel::widgets::HeightColourRamp;
using kestrel::widgets::MapTransform;

namespace {
constexpr double kPi = std::numbers::pi;
bool near(QPointF a, QPointF b, double tol) {
    return std::abs(a.x() - b.x()) <= tol && std::abs(a.y() - b.y()) <= tol;
}
}  // namespace

class TestMapTransform : public QObject {
    Q_OBJECT
  private slots:
    void northUpAxes() {
        MapTransform t;
        t.setViewport({800, 600});
        t.setZoom(100);
        t.setCenter({2, 3});
        QCOMPARE(t.worldToScreen({2, 3}), QPointF(400, 300));
        // +x is up, +y is left (seen from above, right-handed).
        QVERIFY(near(t.worldToScreen({3, 3}), {400, 200}, 1e-9));
        QVERIFY(near(t.worldToScreen({2, 4}), {300, 300}, 1e-9));
    }

    void roundTripsUnderZoomPanRotation_data() {
        QTest::addColumn<double>("zoom");
        QTest::addColumn<double>("cx");
        QTest::addColumn<double>("cy");
        QTest::addColumn<double>("rot");
        QTest::newRow("identity-ish") << 50.0 << 0.0 << 0.0 << 0.0;
        QTest::newRow("zoomed panned") << 731.5 << -12.25 << 44.0 << 0.0;
        QTest::newRow("rotated 30") << 20.0 << 3.0 << -4.0 << kPi / 6;
        QTest::newRow("rotated -135 far") << 3.3 << 1e4 << -2e4 << -3 * kPi / 4;
        QTest::newRow("rotated 180") << 1999.0 << 0.5 << 0.25 << kPi;
    }
    void roundTripsUnderZoomPanRotation() {
        QFETCH(double, zoom);
        QFETCH(double, cx);
        QFETCH(double, cy);
        QFETCH(double, rot);
        MapTransform t;
        t.setViewport({1024, 700});
        t.setZoom(zoom);
        t.setCenter({cx, cy});
        t.setViewRotation(rot);
        for (double x : {-7.0, 0.0, 0.125, 31.0}) {
            for (double y : {-3.5, 0.0, 9.75}) {
                const QPointF w(cx + x, cy + y);
                QVERIFY(near(t.screenToWorld(t.worldToScreen(w)), w, 1e-9 * (1 + std::abs(cx))));
            }
        }
        for (QPointF s : {QPointF(0, 0), QPointF(1024, 700), QPointF(13.5, 600.25)}) {
            QVERIFY(near(t.worldToScreen(t.screenToWorld(s)), s, 1e-6));
        }
        // Distances scale by the zoom whatever the rotation.
        const QPointF a = t.worldToScreen({cx, cy}), b = t.worldToScreen({cx + 1, cy + 1});
        QCOMPARE_LE(std::abs(std::hypot(b.x() - a.x(), b.y() - a.y()) - zoom * std::sqrt(2.0)),
                    1e-6 * zoom);
    }

    void zoomAtKeepsThePointUnderTheCursor() {
        MapTransform t;
        t.setViewport({640, 480});
        t.setZoom(40);
        t.setCenter({1, -2});
        t.setViewRotation(0.7);
        const QPointF cursor(123, 401);
        const QPointF before = t.screenToWorld(cursor);
        QVERIFY(t.zoomAt(cursor, 2.5));
        QCOMPARE(t.zoom(), 100.0);
        QVERIFY(near(t.screenToWorld(cursor), before, 1e-9));
        QVERIFY(t.center() != QPointF(1, -2));  // the centre moved to keep the point
        // Clamped zoom keeps the point too.
        QVERIFY(t.zoomAt(cursor, 1e9));
        QCOMPARE(t.zoom(), MapTransform::kMaxZoom);
        QVERIFY(near(t.screenToWorld(cursor), before, 1e-9));
        // Bad factors change nothing.
        const QPointF c = t.center();
        QVERIFY(!t.zoomAt(cursor, 0.0));
        QVERIFY(!t.zoomAt(cursor, -1.0));
        QVERIFY(!t.zoomAt(cursor, std::nan("")));
        QCOMPARE(t.center(), c);
        QCOMPARE(t.zoom(), MapTransform::kMaxZoom);
    }

    void headingUpPutsTheHeadingUp() {
        for (double yaw : {0.0, 0.4, kPi / 2, 2.5, -1.2}) {
            MapTransform t;
            t.setViewport({500, 500});
            t.setZoom(10);
            t.setCenter({5, 5});
            t.setViewRotation(yaw);
            const QPointF ahead(5 + std::cos(yaw), 5 + std::sin(yaw));
            QVERIFY2(near(t.worldToScreen(ahead), {250, 240}, 1e-9),
                     qPrintable(QString::number(yaw)));
            QCOMPARE_LE(std::abs(t.screenAngleFromUp(yaw)), 1e-12);
        }
        // North up: a heading of +90° (towards +y, left) is drawn rotated anticlockwise, i.e.
        // -90° in the painter's clockwise angles.
        MapTransform t;
        QCOMPARE_LE(std::abs(t.screenAngleFromUp(kPi / 2) + kPi / 2), 1e-12);
    }

    void panFollowsTheDrag() {
        MapTransform t;
        t.setViewport({400, 400});
        t.setZoom(20);
        t.setViewRotation(1.0);
        const QPointF grabbed(100, 300);
        const QPointF w = t.screenToWorld(grabbed);
        t.panByPixels({37, -12});
        QVERIFY(near(t.worldToScreen(w), grabbed + QPointF(37, -12), 1e-9));
    }

    void heightRampIsPerceptualAndClamps() {
        HeightColourRamp ramp(0.0, 3.0);
        QCOMPARE(ramp.rgb(-5.0), ramp.rgb(0.0));
        QCOMPARE(ramp.rgb(99.0), ramp.rgb(3.0));
        QCOMPARE(ramp.rgb(std::nan("")), ramp.rgb(0.0));
        QCOMPARE(ramp.rgb(0.0), qRgb(68, 1, 84));  // viridis ends
        QCOMPARE(ramp.rgb(3.0), qRgb(253, 231, 37));
        // Luma (Rec. 709 weights) rises monotonically from low to high: readable in grey-scale.
        double last = -1;
        for (int k = 0; k <= 30; ++k) {
            const QRgb c = ramp.rgb(k * 0.1);
            const double l = 0.2126 * qRed(c) + 0.7152 * qGreen(c) + 0.0722 * qBlue(c);
            QVERIFY2(l > last, qPrintable(QString::number(k)));
            last = l;
        }
        QVERIFY(!ramp.setRange(2.0, 1.0));
        QCOMPARE(ramp.low(), 0.0);
        QVERIFY(ramp.setRange(-1.0, 1.0));
        QCOMPARE(ramp.rgb(1.0), qRgb(253, 231, 37));
    }

    void rejectsBadValues() {
        MapTransform t;
        t.setZoom(-5);
        QCOMPARE(t.zoom(), MapTransform::kMinZoom);
        t.setZoom(std::nan(""));
        QCOMPARE(t.zoom(), MapTransform::kMinZoom);
        t.setViewRotation(3 * kPi);
        QCOMPARE_LE(std::abs(t.viewRotation() - kPi), 1e-12);
        t.setViewRotation(std::numeric_limits<double>::infinity());
        QCOMPARE_LE(std::abs(t.viewRotation() - kPi), 1e-12);
        QCOMPARE(t.metresFromPixels(10), 10 / MapTransform::kMinZoom);
    }
};

QTEST_GUILESS_MAIN(TestMapTransform)
#include "tst_map_transform.moc"
