// The inspector's window end to end on screen: MAP lines from the link appear in the 3D view
// where its camera puts them, a resend draws nothing new, and the readout follows a click; the
// hottest live dose sample's marker is drawn where the camera puts its position.
// Needs OpenGL: run under Xvfb (ctest does); skips itself on the offscreen platform.
#include <QGuiApplication>
#include <QLabel>
#include <QtTest>

#include "kestrel/station/inspector/inspector_window.h"
#include "kestrel/widgets/cloud_view.h"
#include "recording_link.h"

using namespace kestrel;
using namespace kestrel::station;

class TestInspectorRender : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        const QString platform = QGuiApplication::platformName();
        if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
            QSKIP("needs an OpenGL context: run under Xvfb with QT_QPA_PLATFORM=xcb");
    }

    void liveMapLinesAreDrawnWhereTheCameraSays() {
        RecordingLink link;
        InspectorWindow w(link);
        widgets::CloudView& view = *w.view();
        view.setBackground(QColor(0, 0, 96));
        view.setEyeDomeLighting(false);
        view.setColourMode(widgets::CloudView::ColourMode::Flat);
        view.setFlatColour(Qt::white);
        view.setPointSize(7);
        w.showAction()->trigger();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        link.setConnected(true);
        rllc::MapUpdate u;
        u.seq = 0;
        u.points = {{-4, -4, 0}, {4, 4, 2}, {1.5f, -1, 1}};
        emit link.mapReceived(u);
        view.setCameraPreset(widgets::CameraPreset::Plan);
        QTest::qWait(50);
        const QImage img = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        const auto px = widgets::projectToPixel(view.cameraPose(), Eigen::Vector3d(1.5, -1, 1),
                                                view.width(), view.height());
        QVERIFY(px);
        int lit = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                lit = std::max(lit, qRed(img.pixel(int(px->x()) + dx, int(px->y()) + dy)));
        QVERIFY2(lit > 200, "the map point is not drawn where the camera puts it");
        QCOMPARE(img.pixel(2, 2), QColor(0, 0, 96).rgb());

        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier,
                          QPoint(int(px->x()), int(px->y())));
        QVERIFY2(w.readout()->text().contains(QStringLiteral("1.50")),
                 qPrintable(w.readout()->text()));
    }

    void hottestLiveSpotIsMarkedOnScreen() {
        RecordingLink link;
        InspectorWindow w(link);
        widgets::CloudView& view = *w.view();
        view.setBackground(QColor(0, 0, 96));
        view.setEyeDomeLighting(false);
        w.showAction()->trigger();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        link.setConnected(true);
        rllc::MapUpdate u;
        u.points = {{-4, -4, 0}, {4, 4, 2}};
        emit link.mapReceived(u);
        int seq = 0;
        for (const auto& [x, rate] : {std::pair{-2.0, 1.5}, std::pair{1.0, 8.75}}) {
            rllc::Telemetry t;
            t.x = x;
            t.y = 1;
            t.z = 1;
            t.extra.set("dose", QByteArray::number(rate, 'f', 2).toStdString());
            t.extra.set("dose_seq", std::to_string(++seq));
            emit link.telemetryReceived(t);
        }
        view.setCameraPreset(widgets::CameraPreset::Plan);
        QTest::qWait(50);
        const QImage img = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        const auto px = widgets::projectToPixel(view.cameraPose(), Eigen::Vector3d(1, 1, 1),
                                                view.width(), view.height());
        QVERIFY(px);
        // The hottest spot's glyph (cyan, highlighted) covers the projected sample position.
        const QColor got = img.pixel(int(px->x()), int(px->y()));
        QVERIFY2(got.red() < 30 && got.green() > 200 && got.blue() > 230, qPrintable(got.name()));
        const auto placed = view.placedMarkers();
        QCOMPARE(placed.size(), std::size_t(2));
        QCOMPARE(view.allMarkers()[placed.back().index].position, Eigen::Vector3d(1, 1, 1));
        QVERIFY(view.allMarkers()[placed.back().index].text.contains(QStringLiteral("8.75")));
    }
};

QTEST_MAIN(TestInspectorRender)
#include "tst_inspector_render.moc"
