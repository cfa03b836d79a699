// MapView: click → confirm → exact waypoint under zoom + pan + rotation, Enter/Escape, geofence
// refusal, trail decimation and bound, measuring, wheel zoom at the cursor, drag pan, heading-up,
// follow, PieEye validation, and the tile cache drawing what the direct path draws.
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <cmath>
#include <numbers>

#include "kestrel/widgets/map_toolbar.h"
#include "kestrel/widgets/map_view.h"

#include <QToolButton>

using kestrel::widgets::MapPoint;
using kestrel::widgets::MapToolbar;
using kestrel::widgets::MapView;

namespace {
constexpr double kPi = std::numbers::pi;

// Whether `rgb` appears within `radius` pixels of `p` (a drawn point is a 2 px square; the
// rounding of the tile scale may shift it by a pixel).
bool colourNear(const QImage& img, QPoint p, QRgb rgb, int radius = 1) {
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            if (img.pixel(p + QPoint(dx, dy)) == rgb) return true;
        }
    }
    return false;
}
}  // namespace

class TestMapView : public QObject {
    Q_OBJECT
  private slots:
    void init() {
        m_ = std::make_unique<MapView>();
        m_->resize(640, 480);
        m_->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_.get()));
    }
    void cleanup() { m_.reset(); }

    void clickConfirmGivesExactWorldPointUnderZoomAndRotation() {
        m_->setZoom(83.0);
        m_->centreOn({3.25, -1.5});
        m_->setNorthUp(false);
        m_->setVehiclePose(3.25, -1.5, 0.6);  // heading-up: the view turns by 0.6 rad
        QCOMPARE(m_->view().viewRotation(), 0.6);
        QSignalSpy spy(m_.get(), &MapView::waypointRequested);

        // The waypoint we want, placed at the pixel the transform gives.
        const QPointF goal(4.0, -0.75);
        const QPoint px = m_->view().worldToScreen(goal).toPoint();
        const QPointF expected = m_->view().screenToWorld(px);  // exactly what the pixel means
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, px);
        QCOMPARE(spy.count(), 0);  // a proposal only
        QVERIFY(m_->pendingWaypoint());
        QVERIFY(m_->promptText().contains(QStringLiteral("Go here?")));
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, px + QPoint(3, -2));  // on the marker
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toDouble(), expected.x());
        QCOMPARE(spy.at(0).at(1).toDouble(), expected.y());
        // And that is the goal within half a pixel.
        QCOMPARE_LE(std::abs(expected.x() - goal.x()), 0.71 / 83.0);
        QCOMPARE_LE(std::abs(expected.y() - goal.y()), 0.71 / 83.0);
        QVERIFY(!m_->pendingWaypoint());
        QVERIFY(m_->promptText().isEmpty());
    }

    void enterConfirmsEscapeCancelsClickElsewhereMoves() {
        QSignalSpy spy(m_.get(), &MapView::waypointRequested);
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, QPoint(100, 100));
        QTest::keyClick(m_.get(), Qt::Key_Escape);
        QVERIFY(!m_->pendingWaypoint());
        QTest::keyClick(m_.get(), Qt::Key_Return);
        QCOMPARE(spy.count(), 0);

        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, QPoint(100, 100));
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, QPoint(300, 200));  // moves the proposal
        QCOMPARE(spy.count(), 0);
        const QPointF w = m_->view().screenToWorld(QPointF(300, 200));
        QCOMPARE(*m_->pendingWaypoint(), w);
        QTest::keyClick(m_.get(), Qt::Key_Enter);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toDouble(), w.x());
        QCOMPARE(spy.at(0).at(1).toDouble(), w.y());
    }

    void withWaypointsDisabledAClickProposesNothingAndAPendingOneIsDropped() {
        QSignalSpy spy(m_.get(), &MapView::waypointRequested);
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, QPoint(100, 100));
        QVERIFY(m_->pendingWaypoint());
        m_->setWaypointsEnabled(false);  // a replay
        QVERIFY(!m_->waypointsEnabled());
        QVERIFY(!m_->pendingWaypoint());
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, QPoint(100, 100));
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, QPoint(100, 100));
        QTest::keyClick(m_.get(), Qt::Key_Return);
        m_->confirmWaypoint();
        QVERIFY(!m_->pendingWaypoint());
        QCOMPARE(spy.count(), 0);
        m_->setWaypointsEnabled(true);
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, QPoint(100, 100));
        QTest::keyClick(m_.get(), Qt::Key_Return);
        QCOMPARE(spy.count(), 1);
    }

    void geofenceRefuses() {
        m_->setZoom(50);
        m_->centreOn({0, 0});
        m_->setGeofence(QRectF(QPointF(-2, -2), QPointF(2, 2)));
        QSignalSpy ok(m_.get(), &MapView::waypointRequested);
        QSignalSpy refused(m_.get(), &MapView::waypointRefused);
        const QPoint outside = m_->view().worldToScreen({3, 0}).toPoint();
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, outside);
        QCOMPARE(refused.count(), 1);
        QVERIFY(refused.at(0).at(0).toString().contains(QStringLiteral("outside the geofence")));
        QVERIFY(!m_->pendingWaypoint());
        QTest::keyClick(m_.get(), Qt::Key_Return);
        QCOMPARE(ok.count(), 0);
        const QPoint inside = m_->view().worldToScreen({1.5, -1.0}).toPoint();
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, inside);
        QTest::keyClick(m_.get(), Qt::Key_Return);
        QCOMPARE(ok.count(), 1);
        QCOMPARE(refused.count(), 1);
    }

    void trailIsDecimatedAndBounded() {
        m_->setVehiclePose(0, 0, 0);
        m_->setVehiclePose(0.01, 0, 0);  // 1 cm: dropped
        m_->setVehiclePose(0.04, 0, 0);  // 4 cm from the last kept: dropped
        QCOMPARE(m_->trail().size(), size_t{1});
        m_->setVehiclePose(0.05, 0, 0);  // 5 cm: kept
        QCOMPARE(m_->trail().size(), size_t{2});
        m_->setVehiclePose(0.05, 0.03, 0);
        m_->setVehiclePose(0.05, 0.06, 0);  // 6 cm from (0.05, 0): kept
        QCOMPARE(m_->trail().size(), size_t{3});
        QCOMPARE(m_->trail().back(), QPointF(0.05, 0.06));
        for (size_t k = 0; k < MapView::kTrailMaxPoints + 10; ++k) {
            m_->setVehiclePose(1.0 + 0.1 * static_cast<double>(k), 0, 0);
        }
        QCOMPARE(m_->trail().size(), MapView::kTrailMaxPoints);
        m_->clearTrail();
        QVERIFY(m_->trail().empty());
    }

    void measureByDragAndByTwoClicks() {
        m_->setZoom(40);
        m_->centreOn({0, 0});
        QSignalSpy spy(m_.get(), &MapView::measured);
        QSignalSpy wp(m_.get(), &MapView::waypointRequested);
        const QPoint a = m_->view().worldToScreen({0, 0}).toPoint();
        const QPoint b = m_->view().worldToScreen({3, 4}).toPoint();
        // Shift-drag.
        QTest::mousePress(m_.get(), Qt::LeftButton, Qt::ShiftModifier, a);
        QTest::mouseMove(m_.get(), (a + b) / 2);
        QTest::mouseMove(m_.get(), b);
        QTest::mouseRelease(m_.get(), Qt::LeftButton, Qt::ShiftModifier, b);
        QCOMPARE(spy.count(), 1);
        QCOMPARE_LE(std::abs(spy.at(0).at(0).toDouble() - 5.0), 1.5 / 40.0);
        // Measure tool, two clicks.
        m_->setTool(MapView::Tool::Measure);
        const QPoint c = m_->view().worldToScreen({-1, -1}).toPoint();
        const QPoint d = m_->view().worldToScreen({-1, 1}).toPoint();
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, c);
        QCOMPARE(spy.count(), 1);
        QTest::mouseClick(m_.get(), Qt::LeftButton, {}, d);
        QCOMPARE(spy.count(), 2);
        const QPointF wc = m_->view().screenToWorld(c), wd = m_->view().screenToWorld(d);
        QCOMPARE(*m_->measuredDistance(), std::hypot(wd.x() - wc.x(), wd.y() - wc.y()));
        QCOMPARE(wp.count(), 0);  // measuring never proposes waypoints
        QVERIFY(!m_->pendingWaypoint());
        QTest::keyClick(m_.get(), Qt::Key_Escape);
        QVERIFY(!m_->measuredDistance());
    }

    void wheelZoomsAtTheCursor() {
        m_->setZoom(30);
        m_->setNorthUp(false);
        m_->setVehiclePose(0, 0, 1.1);
        const QPointF cursor(500, 90);
        const QPointF under = m_->view().screenToWorld(cursor);
        QWheelEvent ev(cursor, m_->mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton,
                       Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(m_.get(), &ev);
        QCOMPARE_LE(std::abs(m_->view().zoom() - 30 * 1.44), 1e-9);
        const QPointF now = m_->view().screenToWorld(cursor);
        QCOMPARE_LE(std::hypot(now.x() - under.x(), now.y() - under.y()), 1e-9);
    }

    void dragPansAndStopsFollowing() {
        m_->setFollowVehicle(true);
        m_->setVehiclePose(2, 2, 0);
        QCOMPARE(m_->view().center(), QPointF(2, 2));
        QSignalSpy wp(m_.get(), &MapView::waypointRequested);
        const QPointF grabbed(200, 200);
        const QPointF w = m_->view().screenToWorld(grabbed);
        QTest::mousePress(m_.get(), Qt::LeftButton, {}, QPoint(200, 200));
        QTest::mouseMove(m_.get(), QPoint(230, 210));
        QTest::mouseMove(m_.get(), QPoint(260, 240));
        QTest::mouseRelease(m_.get(), Qt::LeftButton, {}, QPoint(260, 240));
        const QPointF s = m_->view().worldToScreen(w);
        QCOMPARE_LE(std::hypot(s.x() - 260, s.y() - 240), 1e-6);
        QVERIFY(!m_->followVehicle());
        QVERIFY(!m_->pendingWaypoint());  // a drag is not a click
        m_->setVehiclePose(5, 5, 0);
        QVERIFY(m_->view().center() != QPointF(5, 5));
    }

    void toolbarMirrorsTheView() {
        MapToolbar bar(m_.get());
        QVERIFY(bar.northUpButton()->isChecked());
        bar.northUpButton()->click();
        QVERIFY(!m_->northUp());
        bar.trailsButton()->click();
        QVERIFY(!m_->displayTrails());
        bar.headingButton()->click();
        QVERIFY(!m_->displayHeading());
        bar.positionButton()->click();
        QVERIFY(!m_->displayPosition());
        m_->setFollowVehicle(true);
        QVERIFY(bar.followButton()->isChecked());
        bar.measureButton()->click();
        QCOMPARE(m_->tool(), MapView::Tool::Measure);
        QCOMPARE(bar.northUpButton()->text(), QStringLiteral("Rotate North Up"));
    }

    void pieEyeValidation() {
        std::vector<int> levels(31, 0);
        levels[0] = 5;
        QVERIFY(m_->setPieEye(levels));
        levels[3] = 6;
        QVERIFY(!m_->setPieEye(levels));
        levels[3] = -1;
        QVERIFY(!m_->setPieEye(levels));
        QVERIFY(m_->setPieEye({}));
    }

    void pieEyeSliceDrawnAheadOfTheVehicle() {
        m_->setZoom(100);
        m_->centreOn({0, 0});
        m_->setDisplayHeading(false);
        m_->setDisplayPosition(false);
        m_->setVehiclePose(0, 0, kPi / 2);  // facing +y: left on a north-up screen
        std::vector<int> levels(31, 0);
        levels[0] = 5;  // slice 0 is centred on the heading
        QVERIFY(m_->setPieEye(levels));
        const QImage img = m_->grab().toImage();
        const QPointF ahead = m_->view().worldToScreen({0, 1.2});
        const QPointF behind = m_->view().worldToScreen({0, -1.2});
        const QColor a(img.pixel(ahead.toPoint())), b(img.pixel(behind.toPoint()));
        QVERIFY2(a.red() > 150 && a.red() > a.blue() + 60, qPrintable(a.name()));
        QVERIFY2(b.red() < 100, qPrintable(b.name()));
    }

    // The scanner's blind sector: hatched where nothing is known, outlined and tinted blue where
    // the map fills it in; a push drawn as an arrow along its bearing.
    void pieEyeShowsWhatItCannotSeeAndThePush() {
        m_->setZoom(100);
        m_->centreOn({0, 0});
        m_->setDisplayHeading(false);
        m_->setDisplayPosition(false);
        m_->setDisplayTrails(false);
        m_->setVehiclePose(0, 0, 0);  // facing +x
        QVERIFY(m_->setPieEye({}));
        const QImage before = m_->grab().toImage();
        std::vector<MapView::PieSource> src(31, MapView::PieSource::Scan);
        src[15] = src[16] = MapView::PieSource::Unknown;  // 174° and 186°: behind
        src[8] = MapView::PieSource::Map;                 // 93°: to the left (+y)
        m_->setPieEyeSources(src);
        m_->setPieEyeAction(MapView::PieAction::Push, -kPi / 2);  // to the right (−y)
        QCOMPARE(m_->pieEyeAction(), MapView::PieAction::Push);
        const QImage img = m_->grab().toImage();
        const auto changed = [&](QPointF world, int radius_px) {
            const QPoint c = m_->view().worldToScreen(world).toPoint();
            int n = 0;
            for (int dx = -radius_px; dx <= radius_px; ++dx)
                for (int dy = -radius_px; dy <= radius_px; ++dy)
                    n += img.pixel(c + QPoint(dx, dy)) != before.pixel(c + QPoint(dx, dy));
            return n;
        };
        QVERIFY2(changed({-1.0, 0}, 6) > 10, "the unknown sector behind is not hatched");
        QVERIFY2(changed({0, 1.0}, 4) > 10, "the map-filled sector on the left is not drawn");
        QVERIFY2(changed({0, -1.0}, 2) > 5, "no push arrow to the right");
        QCOMPARE(changed({1.0, 0}, 6), 0);  // ahead: scanned, clear, nothing drawn
        // The answer cleared: no arrow.
        m_->setPieEyeAction(MapView::PieAction::Clear, -kPi / 2);
        m_->setPieEyeSources({});
        const QImage cleared = m_->grab().toImage();
        const QPoint right = m_->view().worldToScreen({0, -1.0}).toPoint();
        QCOMPARE(cleared.pixel(right), before.pixel(right));
    }

    void tileCacheDrawsWhatTheDirectPathDraws() {
        m_->setZoom(60);
        m_->centreOn({1, 1});
        m_->setNorthUp(false);
        m_->setVehiclePose(50, 50, 0.3);  // off screen; only the rotation matters
        m_->setDisplayPosition(false);
        std::vector<MapPoint> pts;
        for (int i = 0; i < 40; ++i) {
            for (int j = 0; j < 40; ++j) {
                pts.push_back({static_cast<float>(-3 + i * 0.2), static_cast<float>(-3 + j * 0.2),
                               static_cast<float>(i * 0.07)});
            }
        }
        QCOMPARE(m_->addMapPoints(pts), pts.size());
        QCOMPARE(m_->addMapPoints({{std::nanf(""), 0, 0}}), size_t{0});
        const QImage cached = m_->grab().toImage();
        QVERIFY(m_->layer().cachedTiles() > 0);
        // Points arriving later are patched into the cached tiles, not re-rendered.
        const size_t rendered = m_->layer().tilesRendered();
        QCOMPARE(m_->addMapPoints({{1.1f, 1.1f, 2.9f}}), size_t{1});
        const QImage patched = m_->grab().toImage();
        QCOMPARE(m_->layer().tilesRendered(), rendered);
        QCOMPARE(m_->layer().pointsPatched(), size_t{1});
        const QPoint p = m_->view().worldToScreen({1.1, 1.1}).toPoint();
        const QRgb hot = m_->layer().ramp().rgb(2.9);
        QVERIFY(colourNear(patched, p, hot));
        QVERIFY(!colourNear(cached, p, hot));  // it was not there before
        // A grid point lands where the transform puts it, in its height's colour (i = 5, j = 30).
        const QPoint g = m_->view().worldToScreen({-2.0, 3.0}).toPoint();
        QVERIFY(colourNear(patched, g, m_->layer().ramp().rgb(5 * 0.07f)));
        // Without the cache the same points land on the same pixels (give or take one pixel of
        // rounding at the square's edges): compare the count of coloured pixels.
        m_->setTileCacheEnabled(false);
        const QImage direct = m_->grab().toImage();
        QVERIFY(colourNear(direct, p, hot));
        auto coloured = [](const QImage& im) {
            int n = 0;
            for (int y = 0; y < im.height(); ++y) {
                for (int x = 0; x < im.width(); ++x) {
                    const QColor c(im.pixel(x, y));
                    n += c.green() > 60 && c.green() > c.red();  // viridis greens / teals
                }
            }
            return n;
        };
        const int a = coloured(patched), b = coloured(direct);
        QVERIFY2(a > 1000, qPrintable(QString::number(a)));
        QVERIFY2(std::abs(a - b) < a / 5, qPrintable(QStringLiteral("%1 vs %2").arg(a).arg(b)));
    }

    void manyPendingPointsReRenderTheTile() {
        m_->setZoom(64);  // exactly a cache level: one tile = 4 m
        m_->centreOn({2, 2});
        m_->addMapPoints({{2.0f, 2.0f, 1.0f}});
        m_->grab();
        const size_t rendered = m_->layer().tilesRendered();
        QVERIFY(rendered > 0);
        std::vector<MapPoint> burst(kestrel::widgets::MapPointLayer::kRepaintLimit + 1,
                                    MapPoint{2.5f, 2.5f, 2.0f});
        m_->addMapPoints(burst);
        const QImage img = m_->grab().toImage();
        QCOMPARE(m_->layer().tilesRendered(), rendered + 1);  // that one tile, from the grid
        QCOMPARE(m_->layer().pointsPatched(), size_t{0});
        QVERIFY(colourNear(img, m_->view().worldToScreen({2.5, 2.5}).toPoint(),
                           m_->layer().ramp().rgb(2.0)));
        m_->clearMap();
        QCOMPARE(m_->layer().size(), size_t{0});
        QCOMPARE(m_->layer().cachedTiles(), size_t{0});
    }

  private:
    std::unique_ptr<MapView> m_;
};

QTEST_MAIN(TestMapView)
#include "tst_map_view.moc"
