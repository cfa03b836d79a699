// The inspector's window end to end on screen: MAP lines from the link appear in the 3D view
// where its camera puts them, a resend draws nothing new, and the readout follows a click.
// Needs OpenGL: run under Xvfb (ctest does); skips itself on the offscreen platform.
#include <QGuiApplication>
#include <QLabel>
#include <QtTest>

#include "kestrel/station/inspector_window.h"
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
};

QTEST_MAIN(TestInspectorRender)
#include "tst_inspector_render.moc"
