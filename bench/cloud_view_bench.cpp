// cloud_view_bench: frames per second of CloudView (VTK in a Qt 6 QOpenGLWidget) while the camera
// orbits, with 5·10⁶ points (issue 8 §1 asks for ≥ 30 fps) — eye-dome lighting on and off, the
// whole cloud and the level of detail drawn while the camera moves, and a 10⁵-point baseline in
// the same run. A frame = update() until Qt reports the frame swapped, so
// it counts VTK's render, the blit into Qt's framebuffer and Qt's composition.
// Needs an OpenGL display (xvfb-run -a with QT_QPA_PLATFORM=xcb gives Mesa llvmpipe — software
// rendering, far below a GPU). Usage: cloud_view_bench [--points N] [--seconds S] [--size WxH].
// Prints figures, asserts nothing.
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <string>

#include "kestrel/widgets/cloud_view.h"

using kestrel::widgets::CloudPoint;
using kestrel::widgets::CloudView;

namespace {

struct Options {
    std::size_t points = 5'000'000;
    double seconds = 3.0;
    int width = 1280, height = 720;
};

// A 40 × 30 × 8 m hall: floor, walls, pillars and clutter.
std::vector<CloudPoint> makeCloud(std::size_t n) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<CloudPoint> pts;
    pts.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        const float r = u(rng), a = u(rng), b = u(rng);
        if (r < 0.3f) {
            pts.push_back({-20 + 40 * a, -15 + 30 * b, 0.02f * u(rng)});  // floor
        } else if (r < 0.7f) {
            switch (k % 4) {  // walls
                case 0:
                    pts.push_back({-20 + 40 * a, -15, 8 * b});
                    break;
                case 1:
                    pts.push_back({-20 + 40 * a, 15, 8 * b});
                    break;
                case 2:
                    pts.push_back({-20, -15 + 30 * a, 8 * b});
                    break;
                default:
                    pts.push_back({20, -15 + 30 * a, 8 * b});
                    break;
            }
        } else {
            const float cx = -15 + 5 * float(k % 7), cy = -10 + 5 * float((k / 7) % 5);
            const float t = 2 * std::numbers::pi_v<float> * a;
            pts.push_back({cx + 0.4f * std::cos(t), cy + 0.4f * std::sin(t), 6 * b});  // pillars
        }
    }
    return pts;
}

double measureFps(CloudView& view, double seconds, bool orbit = true) {
    QEventLoop loop;
    bool swapped = false;
    QObject::connect(&view, &QOpenGLWidget::frameSwapped, &loop, [&] {
        swapped = true;
        loop.quit();
    });
    QTimer guard;  // never hang on a lost frame; one timer, restarted per frame
    guard.setSingleShot(true);
    QObject::connect(&guard, &QTimer::timeout, &loop, &QEventLoop::quit);
    QElapsedTimer timer;
    int frames = 0;
    timer.start();
    while (timer.elapsed() < seconds * 1000) {
        if (orbit) {
            view.setCameraPose(kestrel::widgets::orbit(view.cameraPose(), 1.0, 0.0));
        } else {
            view.update();
        }
        swapped = false;
        guard.start(20000);
        loop.exec();
        guard.stop();
        if (!swapped) break;  // no frame within 20 s: report what was counted
        ++frames;
    }
    return frames / (timer.elapsed() / 1000.0);
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--points" && i + 1 < argc) {
            opt.points = std::stoul(argv[++i]);
        } else if (a == "--seconds" && i + 1 < argc) {
            opt.seconds = std::stod(argv[++i]);
        } else if (a == "--size" && i + 1 < argc) {
            if (std::sscanf(argv[++i], "%dx%d", &opt.width, &opt.height) != 2) return 2;
        } else {
            std::fprintf(stderr,
                         "usage: cloud_view_bench [--points N] [--seconds S] [--size WxH]\n");
            return 2;
        }
    }
    QApplication app(argc, argv);
    if (QGuiApplication::platformName() == QLatin1String("offscreen")) {
        std::fprintf(stderr,
                     "cloud_view_bench needs OpenGL: run under xvfb-run with "
                     "QT_QPA_PLATFORM=xcb, or on a desktop\n");
        return 1;
    }
    std::printf("cloud_view_bench: %dx%d, %.1f s per case\n", opt.width, opt.height, opt.seconds);
    const std::size_t baseline = std::min<std::size_t>(100'000, opt.points);
    double base_fps = 0;
    for (const std::size_t n : {baseline, opt.points}) {
        CloudView view;
        view.resize(opt.width, opt.height);
        view.show();
        QElapsedTimer t;
        t.start();
        view.appendPoints(makeCloud(n));
        const double append_ms = t.elapsed();
        view.setCameraPreset(kestrel::widgets::CameraPreset::Perspective);
        measureFps(view, 0.5);  // first upload of the points to the GPU, shader compilation
        for (const bool edl : {false, true}) {
            view.setEyeDomeLighting(edl);
            const double fps = measureFps(view, opt.seconds);
            if (n == baseline && !edl) base_fps = fps;
            std::printf("  %9zu points  EDL %-3s  %7.1f fps  (append %.0f ms)  %.2fx baseline\n", n,
                        edl ? "on" : "off", fps, append_ms, base_fps > 0 ? fps / base_fps : 0);
        }
        // Orbiting with the level of detail a mouse drag uses (at most the default budget).
        view.setInteracting(true);
        for (const bool edl : {false, true}) {
            view.setEyeDomeLighting(edl);
            const double fps = measureFps(view, opt.seconds);
            std::printf(
                "  %9zu points  EDL %-3s  %7.1f fps  orbit with level of detail (%zu drawn)\n", n,
                edl ? "on" : "off", fps, view.drawnPointCount());
        }
        view.setInteracting(false);
        // The same frame again, camera still: what a redraw costs without any camera change.
        view.setEyeDomeLighting(false);
        std::printf("  %9zu points  still camera, EDL off  %7.1f fps\n", n,
                    measureFps(view, opt.seconds, false));
        if (QOpenGLContext* c = view.context())
            std::printf("  GL: %s\n", reinterpret_cast<const char*>(
                                          c->functions()->glGetString(0x1F01 /*GL_RENDERER*/)));
    }
    return 0;
}
