// CloudView rendered by VTK in a Qt 6 QOpenGLWidget, probed pixel by pixel: points appear exactly
// where the camera maths (cloud_camera.h) put them, the rest is background, height colouring
// follows the ramp, and clicks pick / measure through the same maths. Needs an OpenGL context:
// run under Xvfb (ctest does, QT_QPA_PLATFORM=xcb); skips itself on the offscreen platform.
#include <QApplication>
#include <QGuiApplication>
#include <QImage>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <cmath>

#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/map_route_layer.h"

using kestrel::widgets::CameraPreset;
using kestrel::widgets::CloudPoint;
using kestrel::widgets::CloudView;
using kestrel::widgets::Measurement;
using kestrel::widgets::projectToPixel;

namespace {

constexpr int kW = 320, kH = 240;
// Not black: a blank (never blitted) framebuffer must not pass as background.
const QColor kBackground(0, 0, 96);

bool isBackground(QRgb c) {
    return std::abs(qRed(c) - kBackground.red()) <= 2 &&
           std::abs(qGreen(c) - kBackground.green()) <= 2 &&
           std::abs(qBlue(c) - kBackground.blue()) <= 2;
}

// True if every pixel within `r` of (x, y) is background.
bool backgroundNear(const QImage& img, double x, double y, int r) {
    for (int j = int(y) - r; j <= int(y) + r; ++j)
        for (int i = int(x) - r; i <= int(x) + r; ++i)
            if (img.rect().contains(i, j) && !isBackground(img.pixel(i, j))) return false;
    return true;
}

int brightness(QRgb c) {
    return std::max({qRed(c), qGreen(c), qBlue(c)});
}

// The brightest pixel within `r` pixels of (x, y).
int brightestNear(const QImage& img, double x, double y, int r) {
    int best = 0;
    for (int j = int(y) - r; j <= int(y) + r; ++j)
        for (int i = int(x) - r; i <= int(x) + r; ++i)
            if (img.rect().contains(i, j)) best = std::max(best, brightness(img.pixel(i, j)));
    return best;
}

}  // namespace

class TestCloudView : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void init();
    void cleanup();
    void pointsLandWhereTheCameraSays_data();
    void pointsLandWhereTheCameraSays();
    void eyeDomeLightingStillShowsThePoints();
    void heightColouringFollowsTheRamp();
    void doseColouringFollowsItsRampAndGreysUnmeasuredPoints();
    void appendKeepsEarlierPoints();
    void clickPicksAndCtrlClickMeasures();
    void rejectsBadHeightRange();
    void movingCameraDrawsTheDecimatedCloud();
    void chunksKeepInsertionOrderPicksAndDoses();
    void movingFramesDrawTheBudgetWithoutEdlAndTheRestIsRefined();
    void theRefinedFrameDrawsWhatItsTimeAllows();
    void markerIsDrawnAtItsProjectedPointOverTheCloud();
    void markersAreReplacedAndCleared();
    void markerPlacementLeavesOutHiddenOnesAndOrdersHighlightedLast();
    void labelColoursRenderThePalette();
    void routeIsDrawnWhereTheCameraPutsItAndRemoved();
    void ellipsoidIsDrawnAroundItsCentreAndRemoved();

  private:
    double devicePixelRatioOf() const { return view_->devicePixelRatioF(); }
    QImage frame() {
        view_->update();
        QTest::qWait(30);
        return view_->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    }
    CloudView* view_ = nullptr;
};

void TestCloudView::initTestCase() {
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
        QSKIP("needs an OpenGL context: run under Xvfb with QT_QPA_PLATFORM=xcb");
}

void TestCloudView::init() {
    view_ = new CloudView;
    view_->resize(kW, kH);
    view_->setBackground(kBackground);
    view_->setEyeDomeLighting(false);
    view_->setColourMode(CloudView::ColourMode::Flat);
    view_->setFlatColour(Qt::white);
    view_->setPointSize(7);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_));
    QCOMPARE(view_->width(), kW);
}

void TestCloudView::cleanup() {
    delete view_;
    view_ = nullptr;
}

void TestCloudView::pointsLandWhereTheCameraSays_data() {
    QTest::addColumn<int>("preset");
    QTest::newRow("plan") << int(CameraPreset::Plan);
    QTest::newRow("side") << int(CameraPreset::Side);
    QTest::newRow("perspective") << int(CameraPreset::Perspective);
}

void TestCloudView::pointsLandWhereTheCameraSays() {
    QFETCH(int, preset);
    // Two points inside a frame of eight corner points (the frame sets the bounds).
    const std::vector<CloudPoint> probes = {{2.0f, 1.0f, 0.5f}, {-3.0f, -2.5f, 2.0f}};
    std::vector<CloudPoint> pts = probes;
    for (float x : {-5.0f, 5.0f})
        for (float y : {-5.0f, 5.0f})
            for (float z : {0.0f, 3.0f})
                pts.push_back({x, y, z});
    view_->appendPoints(pts);
    view_->setCameraPreset(static_cast<CameraPreset>(preset));
    const QImage img = frame();
    QCOMPARE(img.width(), kW);  // devicePixelRatio 1 under Xvfb

    for (const CloudPoint& p : probes) {
        const auto px =
            projectToPixel(view_->cameraPose(), Eigen::Vector3d(p[0], p[1], p[2]), kW, kH);
        QVERIFY(px);
        // Point size 7: the pixel the camera names (±1 for rasterisation) is lit.
        QVERIFY2(brightestNear(img, px->x(), px->y(), 1) > 200,
                 qPrintable(QStringLiteral("no point at (%1, %2)").arg(px->x()).arg(px->y())));
    }
    // Where no point projects, background: the first probe's mirror images (through the origin,
    // across x, across y) that land at least 8 px from every point of the cloud.
    int empty_probes = 0;
    for (const Eigen::Vector3d& m :
         {Eigen::Vector3d(-2, -1, 0.5), Eigen::Vector3d(-2, 1, 0.5), Eigen::Vector3d(2, -1, 0.5)}) {
        const auto mp = projectToPixel(view_->cameraPose(), m, kW, kH);
        QVERIFY(mp);
        bool clear = true;
        for (const CloudPoint& p : pts) {
            const auto q =
                projectToPixel(view_->cameraPose(), Eigen::Vector3d(p[0], p[1], p[2]), kW, kH);
            if ((*q - *mp).norm() < 8) clear = false;
        }
        if (!clear) continue;
        ++empty_probes;
        QVERIFY(backgroundNear(img, mp->x(), mp->y(), 2));
    }
    QVERIFY(empty_probes > 0);
    QVERIFY(isBackground(img.pixel(kW / 2, 2)));
    QVERIFY(isBackground(img.pixel(2, kH / 2)));
    // Alpha forced to 1: an opaque widget.
    QCOMPARE(qAlpha(view_->grabFramebuffer().pixel(kW / 2, kH / 2)), 255);
}

void TestCloudView::eyeDomeLightingStillShowsThePoints() {
    view_->appendPoints({{0, 0, 0}, {4, 4, 1}, {-4, -4, 1}});
    view_->setCameraPreset(CameraPreset::Plan);
    view_->setEyeDomeLighting(true);
    QVERIFY(view_->eyeDomeLighting());
    const QImage img = frame();
    const auto px = projectToPixel(view_->cameraPose(), Eigen::Vector3d(0, 0, 0), kW, kH);
    QVERIFY(brightestNear(img, px->x(), px->y(), 1) > 100);
    QVERIFY(isBackground(img.pixel(3, 3)));
}

void TestCloudView::heightColouringFollowsTheRamp() {
    view_->setColourMode(CloudView::ColourMode::Height);
    QVERIFY(view_->setHeightRange(0, 4));
    const Eigen::Vector3d low(-2, 0, 0), high(2, 0, 4);
    view_->appendPoints({{-2, 0, 0}, {2, 0, 4}});
    view_->setCameraPreset(CameraPreset::Plan);
    const QImage img = frame();
    const auto pl = projectToPixel(view_->cameraPose(), low, kW, kH);
    const auto ph = projectToPixel(view_->cameraPose(), high, kW, kH);
    const QRgb cl = img.pixel(int(pl->x()), int(pl->y()));
    const QRgb ch = img.pixel(int(ph->x()), int(ph->y()));
    // Viridis: low = dark purple (68, 1, 84), high = yellow (253, 231, 37).
    QVERIFY2(qBlue(cl) > qGreen(cl) && qRed(cl) < 120, qPrintable(QString::number(cl, 16)));
    QVERIFY2(qRed(ch) > 200 && qGreen(ch) > 180 && qBlue(ch) < 100,
             qPrintable(QString::number(ch, 16)));
}

void TestCloudView::doseColouringFollowsItsRampAndGreysUnmeasuredPoints() {
    // Two samples on the path: 0 µSv/h near the first point, 10 near the second; the third point
    // lies beyond reach of both. Heights are equal, so height colouring could not tell them apart.
    using kestrel::widgets::DoseField;
    view_->setDoseField(DoseField({{{-2, 0, 1}, 0.0}, {{2, 0, 1}, 10.0}}, 1.5));
    const Eigen::Vector3d cold(-2, 0, 0), hot(2, 0, 0), none(0, 3, 0);
    view_->appendPoints({{-2, 0, 0}, {2, 0, 0}, {0, 3, 0}});
    QCOMPARE(view_->pointDose(0), 0.0);
    QCOMPARE(view_->pointDose(1), 10.0);
    QVERIFY(std::isnan(view_->pointDose(2)));
    view_->setColourMode(CloudView::ColourMode::Dose);
    QVERIFY(view_->setDoseRange(0, 10));
    QVERIFY(!view_->setDoseRange(3, 3));
    view_->setCameraPreset(CameraPreset::Plan);
    const QImage img = frame();
    auto at = [&](const Eigen::Vector3d& p) {
        const auto px = projectToPixel(view_->cameraPose(), p, kW, kH);
        return img.pixel(int(px->x()), int(px->y()));
    };
    const QRgb c = at(cold), h = at(hot), n = at(none);
    // The ramp's ends: (85, 15, 109) and (252, 255, 164); no sample within reach: grey (115).
    auto near = [](QRgb got, int r, int g, int b) {
        return std::abs(qRed(got) - r) <= 6 && std::abs(qGreen(got) - g) <= 6 &&
               std::abs(qBlue(got) - b) <= 6;
    };
    QVERIFY2(near(c, 85, 15, 109), qPrintable(QString::number(c, 16)));
    QVERIFY2(near(h, 252, 255, 164), qPrintable(QString::number(h, 16)));
    QVERIFY2(near(n, 115, 115, 115), qPrintable(QString::number(n, 16)));
    // A field set afterwards recolours the stored points: now the third is measured, hot.
    view_->setDoseField(DoseField({{{0, 3, 0.5}, 20.0}}, 1.0));
    QCOMPARE(view_->pointDose(2), 20.0);
    QVERIFY(std::isnan(view_->pointDose(0)));
    const QImage img2 = frame();
    const auto pn = projectToPixel(view_->cameraPose(), none, kW, kH);
    QVERIFY(near(img2.pixel(int(pn->x()), int(pn->y())), 252, 255, 164));
}

void TestCloudView::appendKeepsEarlierPoints() {
    view_->appendPoints({{1, 2, 3}});
    view_->appendPoints({{4, 5, 6}, {7, 8, 9}});
    view_->appendPoints({{NAN, 0, 0}});  // dropped
    QCOMPARE(view_->pointCount(), std::size_t(3));
    const auto pts = view_->points();
    QCOMPARE(pts[0][0], 1.0f);
    QCOMPARE(pts[2][2], 9.0f);
    QCOMPARE(view_->bounds().max.z(), 9.0);
    view_->clearPoints();
    QCOMPARE(view_->pointCount(), std::size_t(0));
}

void TestCloudView::clickPicksAndCtrlClickMeasures() {
    view_->appendPoints({{1, 1, 0}, {4, 5, 0}, {-5, -5, 0}, {5, 5, 2}});
    view_->setCameraPreset(CameraPreset::Plan);
    frame();
    QSignalSpy picked(view_, &CloudView::pointPicked);
    QSignalSpy measured(view_, &CloudView::measured);
    const auto a = projectToPixel(view_->cameraPose(), Eigen::Vector3d(1, 1, 0), kW, kH);
    const auto b = projectToPixel(view_->cameraPose(), Eigen::Vector3d(4, 5, 0), kW, kH);
    QTest::mouseClick(view_, Qt::LeftButton, Qt::NoModifier, QPoint(int(a->x()), int(a->y())));
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.at(0).at(0).toDouble(), 1.0);
    QCOMPARE(picked.at(0).at(1).toDouble(), 1.0);
    QTest::mouseClick(view_, Qt::LeftButton, Qt::ControlModifier, QPoint(int(b->x()), int(b->y())));
    QCOMPARE(picked.count(), 2);
    QCOMPARE(measured.count(), 1);
    const auto m = measured.at(0).at(0).value<Measurement>();
    QCOMPARE(m.distance_m, 5.0);
    QCOMPARE(view_->picks().size(), std::size_t(2));
    // A click on empty space picks nothing; Escape clears.
    QTest::mouseClick(view_, Qt::LeftButton, Qt::NoModifier, QPoint(kW / 2, 3));
    QCOMPARE(picked.count(), 2);
    QTest::keyClick(view_, Qt::Key_Escape);
    QVERIFY(view_->picks().empty());
}

void TestCloudView::rejectsBadHeightRange() {
    QVERIFY(!view_->setHeightRange(3, 3));
    QVERIFY(!view_->setHeightRange(NAN, 1));
    QCOMPARE(view_->heightLow(), 0.0);
    QCOMPARE(view_->heightHigh(), 3.0);
}

void TestCloudView::movingCameraDrawsTheDecimatedCloud() {
    // Budget 1 with three points: the first 64 of the 256 LOD classes hold point 0 alone
    // (cloud_lod.h), so only point 0 is drawn while the camera moves.
    view_->setInteractivePointBudget(1);
    view_->appendPoints({{-3, -3, 0}, {3, 3, 0}, {3, -3, 0}});
    view_->setCameraPreset(CameraPreset::Plan);
    const auto p0 = projectToPixel(view_->cameraPose(), Eigen::Vector3d(-3, -3, 0), kW, kH);
    const auto p1 = projectToPixel(view_->cameraPose(), Eigen::Vector3d(3, 3, 0), kW, kH);
    QCOMPARE(view_->drawnPointCount(), std::size_t(3));
    view_->setInteracting(true);
    QCOMPARE(view_->drawnPointCount(), std::size_t(1));
    QImage img = frame();
    QVERIFY(brightestNear(img, p0->x(), p0->y(), 1) > 200);
    QVERIFY(backgroundNear(img, p1->x(), p1->y(), 2));
    view_->setInteracting(false);  // at rest: every point again
    img = frame();
    QVERIFY(brightestNear(img, p1->x(), p1->y(), 1) > 200);
    // A drag with the mouse is an interaction; the release ends it.
    QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
    QMouseEvent move(QEvent::MouseMove, QPointF(140, 100), view_->mapToGlobal(QPointF(140, 100)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view_, &move);
    QVERIFY(view_->interacting());
    QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, QPoint(140, 100));
    QVERIFY(!view_->interacting());
}

void TestCloudView::chunksKeepInsertionOrderPicksAndDoses() {
    // More than one chunk: a first append fills chunk 0 and starts chunk 1, a second one grows it.
    const std::size_t n0 = kestrel::widgets::kLodChunkPoints + 5, n1 = 7;
    std::vector<CloudPoint> a(n0), b(n1);
    for (std::size_t i = 0; i < n0; ++i)
        a[i] = {float(i % 1000) * 0.001f - 10, -10, float(i / 1000) * 0.001f};
    for (std::size_t i = 0; i < n1; ++i)
        b[i] = {2.0f + float(i), 1.0f, 0.5f};
    view_->appendPoints(a);
    view_->appendPoints(b);
    QCOMPARE(view_->pointCount(), n0 + n1);
    const auto all = view_->points();
    QCOMPARE(all[0], a[0]);
    QCOMPARE(all[n0 - 1], a[n0 - 1]);
    QCOMPARE(all[n0 + 3], b[3]);
    // A dose field reaching only the second append's points: indices past the chunk boundary.
    view_->setDoseField(kestrel::widgets::DoseField({{Eigen::Vector3d(5, 1, 0.5), 4.0}}, 1.5));
    QCOMPARE(view_->pointDose(n0 + 3), 4.0);        // x = 5
    QVERIFY(std::isnan(view_->pointDose(n0 + 0)));  // x = 2, 3 m away
    QVERIFY(std::isnan(view_->pointDose(0)));
    QVERIFY(std::isnan(view_->pointDose(n0 + n1)));  // past the end
    // A pick in the second chunk reports its global index.
    view_->setCameraPreset(CameraPreset::Plan);
    const auto px = projectToPixel(view_->cameraPose(), Eigen::Vector3d(5, 1, 0.5), kW, kH);
    QVERIFY(px);
    const auto hit = view_->pickAt(QPoint(int(px->x()), int(px->y())));
    QVERIFY(hit);
    QCOMPARE(hit->index, n0 + 3);
}

void TestCloudView::movingFramesDrawTheBudgetWithoutEdlAndTheRestIsRefined() {
    std::vector<CloudPoint> pts(20'000);
    for (std::size_t i = 0; i < pts.size(); ++i)
        pts[i] = {float(i % 200) * 0.02f - 2, float(i / 200) * 0.04f - 2, 0};
    view_->appendPoints(pts);
    view_->setEyeDomeLighting(true);
    view_->setInteractivePointBudget(1000);
    QCOMPARE(view_->interactivePointBudget(), std::size_t(1000));
    QVERIFY(!view_->interactiveQuality().adaptive_budget);
    QSignalSpy swapped(view_, &QOpenGLWidget::frameSwapped);
    view_->setInteracting(true);
    QVERIFY(swapped.wait(5000));
    QVERIFY(view_->lastFrame().moving);
    QVERIFY(!view_->lastFrame().edl);  // eye-dome lighting waits for the rest
    QVERIFY(view_->lastFrame().drawn <= 1000);
    QVERIFY(view_->lastFrame().drawn >= 500);  // and about the budget, not a token few
    QCOMPARE(view_->lastFrame().drawn, view_->drawnPointCount());
    // Half resolution while moving: VTK renders a quarter of the pixels.
    auto q = view_->interactiveQuality();
    q.moving_render_scale = 0.5;
    view_->setInteractiveQuality(q);
    QVERIFY(swapped.wait(5000));
    QVERIFY(view_->lastFrame().moving);
    QCOMPARE(view_->lastFrame().render_width, int(std::lround(kW * devicePixelRatioOf())) / 2);
    view_->setInteracting(false);
    QVERIFY(swapped.wait(5000));
    QVERIFY(!view_->lastFrame().moving);  // the refined frame: everything, with EDL
    QVERIFY(view_->lastFrame().edl);
    QCOMPARE(view_->lastFrame().drawn, pts.size());
    QCOMPARE(view_->lastFrame().render_width, int(std::lround(kW * devicePixelRatioOf())));
}

void TestCloudView::theRefinedFrameDrawsWhatItsTimeAllows() {
    // 300 000 points: more than a refined frame draws before its cost per point is measured
    // (budget.initial_points = 250 000), and enough for the measurement (kStillProbePoints).
    std::vector<CloudPoint> pts(300'000);
    for (std::size_t i = 0; i < pts.size(); ++i)
        pts[i] = {float(i % 600) * 0.01f - 3, float(i / 600) * 0.012f - 3, 0};
    auto q = view_->interactiveQuality();
    q.still_frame_ms = 1e9;  // any machine draws everything within this
    view_->setInteractiveQuality(q);
    QSignalSpy swapped(view_, &QOpenGLWidget::frameSwapped);
    view_->appendPoints(pts);
    // Unmeasured: a probe first, whole LOD classes within 250 000 points.
    const std::size_t probe = view_->stillPointCount();
    QVERIFY2(probe <= 250'000 && probe > 240'000, qPrintable(QString::number(probe)));
    QTRY_COMPARE_WITH_TIMEOUT(view_->lastFrame().drawn, probe, 10000);
    // Measured: the refined frame that follows by itself draws every point.
    QCOMPARE(view_->stillPointCount(), pts.size());
    QTRY_COMPARE_WITH_TIMEOUT(view_->lastFrame().drawn, pts.size(), 10000);
    QVERIFY(!view_->lastFrame().moving);

    // A time no machine meets: the refined frame falls to the coarsest level, a uniform
    // subsample, and is not followed by another (nothing more is affordable).
    q.still_frame_ms = 1e-9;
    view_->setInteractiveQuality(q);
    QVERIFY(view_->stillPointCount() < 2000);
    QVERIFY(view_->stillPointCount() >= 1);
    const std::size_t coarsest = view_->stillPointCount();
    QTRY_COMPARE_WITH_TIMEOUT(view_->lastFrame().drawn, coarsest, 10000);
    const qsizetype frames = swapped.count();
    QTest::qWait(300);
    QCOMPARE(swapped.count(), frames);
    // Unlimited: every point, whatever it costs.
    q.still_frame_ms = 0;
    view_->setInteractiveQuality(q);
    QCOMPARE(view_->stillPointCount(), pts.size());
    QTRY_COMPARE_WITH_TIMEOUT(view_->lastFrame().drawn, pts.size(), 10000);
}

namespace {
bool nearRgb(QRgb got, const QColor& want, int tol = 6) {
    return std::abs(qRed(got) - want.red()) <= tol && std::abs(qGreen(got) - want.green()) <= tol &&
           std::abs(qBlue(got) - want.blue()) <= tol;
}
// Pixels within `r` of (x, y) of colour `want`.
int countNear(const QImage& img, double x, double y, int r, const QColor& want) {
    int n = 0;
    for (int j = int(y) - r; j <= int(y) + r; ++j)
        for (int i = int(x) - r; i <= int(x) + r; ++i)
            if (img.rect().contains(i, j) && nearRgb(img.pixel(i, j), want)) ++n;
    return n;
}
int countAll(const QImage& img, const QColor& want) {
    return countNear(img, img.width() / 2, img.height() / 2, std::max(img.width(), img.height()),
                     want);
}
const QColor kMarkerGreen(0, 255, 0);
}  // namespace

void TestCloudView::markerIsDrawnAtItsProjectedPointOverTheCloud() {
    using kestrel::widgets::CloudMarker;
    // A white cloud with a point exactly under the marker, seen in perspective: the marker's
    // glyph covers the point (drawn over the cloud), centred where the camera projects it.
    std::vector<CloudPoint> pts;
    for (float x : {-5.0f, 5.0f})
        for (float y : {-5.0f, 5.0f})
            pts.push_back({x, y, 0});
    pts.push_back({2, 1, 0.5f});
    view_->appendPoints(pts);
    view_->setCameraPreset(CameraPreset::Perspective);
    const Eigen::Vector3d at(2, 1, 0.5);
    view_->setMarkers(QStringLiteral("test"),
                      {CloudMarker{at, QStringLiteral("hot 9.0"), kMarkerGreen, false}});
    QCOMPARE(view_->markers(QStringLiteral("test")).size(), std::size_t(1));
    QImage img = frame();
    const auto px = projectToPixel(view_->cameraPose(), at, kW, kH);
    QVERIFY(px);
    QVERIFY2(nearRgb(img.pixel(int(px->x()), int(px->y())), kMarkerGreen),
             qPrintable(QString::number(img.pixel(int(px->x()), int(px->y())), 16)));
    const auto placed = view_->placedMarkers();
    QCOMPARE(placed.size(), std::size_t(1));
    QCOMPARE(placed[0].anchor.x(), px->x());
    const QRectF label = placed[0].label;
    // The glyph is a diamond of half size 6 px: solid within 2 px of the anchor; elsewhere the
    // marker's colour only frames its label (whose text is light grey on black).
    QVERIFY(countNear(img, px->x(), px->y(), 2, kMarkerGreen) >= 20);
    int stray = 0;
    for (int j = 0; j < img.height(); ++j)
        for (int i = 0; i < img.width(); ++i)
            if (nearRgb(img.pixel(i, j), kMarkerGreen) &&
                std::hypot(i - px->x(), j - px->y()) > 8 &&
                !label.adjusted(-1.5, -1.5, 1.5, 1.5).contains(i + 0.5, j + 0.5))
                ++stray;
    QCOMPARE(stray, 0);
    // The label: its box lies right of and above the glyph, dark with light text.
    QVERIFY(label.left() > px->x() && label.bottom() < px->y());
    int light = 0, dark = 0;
    for (int j = int(label.top()) + 4; j < int(label.bottom()) - 3; ++j)
        for (int i = int(label.left()) + 4; i < int(label.right()) - 3; ++i) {
            const int b = brightness(img.pixel(i, j));
            light += b > 150;
            dark += b < 40;
        }
    QVERIFY2(light > 10 && dark > light, qPrintable(QStringLiteral("%1 %2").arg(light).arg(dark)));
    // Not subject to the level of detail: with one point drawn while moving, still there.
    view_->setInteractivePointBudget(1);
    view_->setInteracting(true);
    img = frame();
    QVERIFY(nearRgb(img.pixel(int(px->x()), int(px->y())), kMarkerGreen));
    view_->setInteracting(false);
}

void TestCloudView::markersAreReplacedAndCleared() {
    using kestrel::widgets::CloudMarker;
    view_->appendPoints({{-5, -5, 0}, {5, 5, 0}});
    view_->setCameraPreset(CameraPreset::Plan);
    const Eigen::Vector3d a(-2, 2, 0), b(3, -1, 0);
    const QColor blue(0, 128, 255);
    view_->setMarkers(QStringLiteral("one"), {CloudMarker{a, QString(), kMarkerGreen, false}});
    view_->addMarker(QStringLiteral("two"), CloudMarker{b, QString(), blue, false});
    QCOMPARE(view_->allMarkers().size(), std::size_t(2));
    QImage img = frame();
    const auto pa = projectToPixel(view_->cameraPose(), a, kW, kH);
    const auto pb = projectToPixel(view_->cameraPose(), b, kW, kH);
    QVERIFY(nearRgb(img.pixel(int(pa->x()), int(pa->y())), kMarkerGreen));
    QVERIFY(nearRgb(img.pixel(int(pb->x()), int(pb->y())), blue));
    // Replacing set "one" moves its marker; set "two" stays.
    view_->setMarkers(QStringLiteral("one"),
                      {CloudMarker{b + Eigen::Vector3d(0, 3, 0), QString(), kMarkerGreen, false}});
    img = frame();
    QVERIFY(backgroundNear(img, pa->x(), pa->y(), 2));
    QVERIFY(nearRgb(img.pixel(int(pb->x()), int(pb->y())), blue));
    QVERIFY(countAll(img, kMarkerGreen) > 20);
    view_->clearMarkers(QStringLiteral("one"));
    img = frame();
    QCOMPARE(countAll(img, kMarkerGreen), 0);
    QVERIFY(nearRgb(img.pixel(int(pb->x()), int(pb->y())), blue));
    view_->setMarkers(QStringLiteral("two"), {});  // an empty list removes the set
    QVERIFY(view_->allMarkers().empty());
    img = frame();
    QCOMPARE(countAll(img, blue), 0);
    view_->addMarker(QStringLiteral("x"), CloudMarker{a, QString(), blue, false});
    view_->clearAllMarkers();
    QVERIFY(view_->allMarkers().empty());
}

void TestCloudView::markerPlacementLeavesOutHiddenOnesAndOrdersHighlightedLast() {
    using kestrel::widgets::CloudMarker;
    using kestrel::widgets::placeMarkers;
    kestrel::widgets::CameraPose pose;  // plan view of a 20 m high area around the origin
    pose.position = {0, 0, 10};
    pose.focal = {0, 0, 0};
    pose.up = {1, 0, 0};
    pose.parallel = false;
    const std::vector<CloudMarker> m = {
        {{0, 0, 0}, QStringLiteral("centre"), Qt::red, true},
        {{0, 0, 5}, QStringLiteral("near"), Qt::red, false},
        {{0, 0, 20}, QStringLiteral("behind"), Qt::red, false},
        {{500, 0, 0}, QStringLiteral("outside"), Qt::red, false},
        {{NAN, 0, 0}, QStringLiteral("bad"), Qt::red, false},
        {{0, 0, -3}, QString(), Qt::red, false},
    };
    const auto placed = placeMarkers(pose, m, kW, kH, QFont());
    QCOMPARE(placed.size(), std::size_t(3));
    QCOMPARE(placed[0].index, std::size_t(5));  // farthest first
    QVERIFY(placed[0].label.isEmpty());         // no text, no label
    QCOMPARE(placed[1].index, std::size_t(1));
    QCOMPARE(placed[2].index, std::size_t(0));  // highlighted last, though not the nearest
    QCOMPARE(placed[2].radius_px, kestrel::widgets::MarkerStyle::kHighlightRadiusPx);
    QVERIFY(std::abs(placed[2].anchor.x() - kW / 2.0) < 1e-6);
    // A marker at the right edge keeps its label inside the viewport, left of the glyph.
    const auto edge = projectToPixel(pose, Eigen::Vector3d(0, 0, 0), kW, kH);
    QVERIFY(edge);
    kestrel::widgets::CameraPose shifted = pose;
    const double half_w = std::tan(15 * M_PI / 180) * 10 * kW / kH;  // 30° field of view
    const std::vector<CloudMarker> e = {
        {{0, -half_w * 0.98, 0}, QStringLiteral("at the edge"), Qt::red, false}};
    const auto pe = placeMarkers(shifted, e, kW, kH, QFont());
    QCOMPARE(pe.size(), std::size_t(1));
    QVERIFY2(pe[0].anchor.x() > kW - 10, qPrintable(QString::number(pe[0].anchor.x())));
    QVERIFY(pe[0].label.right() <= kW && pe[0].label.right() < pe[0].anchor.x());
}

void TestCloudView::labelColoursRenderThePalette() {
    const QColor red(230, 30, 30), green(30, 200, 60), blue(40, 90, 250);
    view_->setLabelPalette({{red, QStringLiteral("zero")},
                            {green, QStringLiteral("one")},
                            {blue, QStringLiteral("two")}});
    QCOMPARE(view_->labelPalette().size(), std::size_t(3));
    const std::vector<CloudPoint> pts = {{-3, -3, 0}, {3, 3, 0}, {3, -3, 0}, {-3, 3, 0}, {0, 0, 0}};
    QVERIFY(!view_->appendPoints(pts, {0, 1}));  // one label per point, or nothing
    QCOMPARE(view_->pointCount(), std::size_t(0));
    QVERIFY(view_->appendPoints(pts, {0, 1, 2, 9, 1}));
    QCOMPARE(view_->pointLabel(2), std::uint8_t(2));
    QCOMPARE(view_->pointLabel(3), std::uint8_t(9));
    view_->appendPoints({{0, 4, 0}});  // without labels: label 0
    QCOMPARE(view_->pointLabel(5), std::uint8_t(0));
    view_->setColourMode(CloudView::ColourMode::Label);
    view_->setCameraPreset(CameraPreset::Plan);
    QImage img = frame();
    auto at = [&](const CloudPoint& p) {
        const auto px =
            projectToPixel(view_->cameraPose(), Eigen::Vector3d(p[0], p[1], p[2]), kW, kH);
        return img.pixel(int(px->x()), int(px->y()));
    };
    QVERIFY2(nearRgb(at(pts[0]), red), qPrintable(QString::number(at(pts[0]), 16)));
    QVERIFY2(nearRgb(at(pts[1]), green), qPrintable(QString::number(at(pts[1]), 16)));
    QVERIFY2(nearRgb(at(pts[2]), blue), qPrintable(QString::number(at(pts[2]), 16)));
    QVERIFY2(nearRgb(at(pts[3]), QColor::fromRgb(CloudView::kUnlabelledRgb)),
             qPrintable(QString::number(at(pts[3]), 16)));  // no palette entry: grey
    QVERIFY(nearRgb(at({0, 4, 0}), red));
    // A new palette recolours the stored points; other modes ignore the labels.
    view_->setLabelPalette({{blue, QString()}, {red, QString()}});
    img = frame();
    QVERIFY(nearRgb(at(pts[0]), blue));
    QVERIFY(nearRgb(at(pts[1]), red));
    QVERIFY(nearRgb(at(pts[2]), QColor::fromRgb(CloudView::kUnlabelledRgb)));
    view_->setColourMode(CloudView::ColourMode::Flat);
    img = frame();
    QVERIFY(nearRgb(at(pts[0]), Qt::white));
}

void TestCloudView::routeIsDrawnWhereTheCameraPutsItAndRemoved() {
    using kestrel::widgets::MapRouteLayer;
    using kestrel::widgets::Route;
    std::vector<CloudPoint> frame_pts;  // bounds only, far from the route
    for (float x : {-5.0f, 5.0f})
        for (float y : {-5.0f, 5.0f})
            frame_pts.push_back({x, y, 0});
    view_->appendPoints(frame_pts);
    view_->setCameraPreset(CameraPreset::Plan);
    Route r;
    r.id = 2;
    r.style = Route::Style::Flying;
    r.points = {{-3, -3, 1}, {3, -3, 1}, {3, 3, 1}};
    view_->setRoute(r);
    QCOMPARE(view_->routeSegmentCount(), std::size_t(2));  // solid: one line per leg
    const auto px = [&](double x, double y) {
        return *projectToPixel(view_->cameraPose(), Eigen::Vector3d(x, y, 1), kW, kH);
    };
    QImage img = frame();
    const QColor flying = MapRouteLayer::colour(Route::Style::Flying);
    for (const Eigen::Vector2d& p : {px(0, -3), px(3, 0), px(-2, -3), px(3, 2)})
        QVERIFY2(countNear(img, p.x(), p.y(), 2, flying) > 0,
                 qPrintable(QStringLiteral("no route at (%1, %2)").arg(p.x()).arg(p.y())));
    QVERIFY(countNear(img, px(-3, 3).x(), px(-3, 3).y(), 3, flying) == 0);  // off the route
    // Proposed: dashes (0.25 m every 0.40 m) in its own colour.
    r.style = Route::Style::Proposed;
    view_->setRoute(r);
    QVERIFY(view_->routeSegmentCount() > 20);
    img = frame();
    const QColor proposed = MapRouteLayer::colour(Route::Style::Proposed);
    QVERIFY(countNear(img, px(-2.9, -3).x(), px(-2.9, -3).y(), 2, proposed) > 0);  // a dash
    QCOMPARE(countAll(img, flying), 0);
    // Removed.
    view_->setRoute(std::nullopt);
    QCOMPARE(view_->routeSegmentCount(), std::size_t(0));
    QVERIFY(!view_->route());
    img = frame();
    QCOMPARE(countAll(img, proposed), 0);
}

// Seen from above, an ellipsoid of semi-axes 2 m along x and 1 m along y around (1, 0, 1): its
// outline passes through (3, 0) and (1, 1); the two vertical sections are seen edge-on.
void TestCloudView::ellipsoidIsDrawnAroundItsCentreAndRemoved() {
    std::vector<CloudPoint> frame_pts;  // bounds only, far from the ellipsoid
    for (float x : {-5.0f, 5.0f})
        for (float y : {-5.0f, 5.0f})
            frame_pts.push_back({x, y, 0});
    view_->appendPoints(frame_pts);
    view_->setCameraPreset(CameraPreset::Plan);
    kestrel::widgets::CloudEllipsoid e;
    e.centre = {1, 0, 1};
    e.semi_axes = {2, 1, 0.5};
    const QColor colour(255, 220, 0);
    view_->setEllipsoids({e}, colour);
    QCOMPARE(view_->ellipsoids().size(), 1u);
    QCOMPARE(view_->ellipsoidSegmentCount(), std::size_t(3 * 48));
    const auto px = [&](double x, double y) {
        return *projectToPixel(view_->cameraPose(), Eigen::Vector3d(x, y, 1), kW, kH);
    };
    QImage img = frame();
    for (const Eigen::Vector2d& p : {px(3, 0), px(-1, 0), px(1, 1), px(1, -1)})
        QVERIFY2(countNear(img, p.x(), p.y(), 2, colour) > 0,
                 qPrintable(QStringLiteral("no outline at (%1, %2)").arg(p.x()).arg(p.y())));
    // Inside, off the two sections seen edge-on (the lines y = 0 and x = 1): nothing.
    QCOMPARE(countNear(img, px(2, 0.5).x(), px(2, 0.5).y(), 3, colour), 0);
    view_->setEllipsoids({}, colour);
    QCOMPARE(view_->ellipsoidSegmentCount(), std::size_t(0));
    img = frame();
    QCOMPARE(countAll(img, colour), 0);
}

QTEST_MAIN(TestCloudView)
#include "tst_cloud_view.moc"
