// cloud_view_bench: where CloudView's frame time goes and how interactive it is (issue 8 §1 asks
// for ≥ 30 frames/s with 5·10⁶ points), for each cloud size given (default 10⁵, 10⁶, 5·10⁶):
//  1. stages of a still frame, with glFinish() between them (CloudView::setFrameProfiling): VTK's
//     render (first frame: with the upload), the blit into Qt's framebuffer, and Qt's composition
//     and swap (the rest up to frameSwapped) — with and without eye-dome lighting, point size 1 /
//     2 / 4, height colours and flat; an empty view gives the fixed cost of a frame;
//  2. orbiting (the camera held moving, one orbit step per frame, as a drag does) and then the
//     time from the release to the refined still frame swapped, for the pre-round-5 behaviour
//     ("old": a fixed budget of at most 10⁶ points as every 2^k-th point, EDL kept while moving)
//     and the current defaults ("new": adaptive budget for 30 frames/s, EDL off while moving, the
//     refined frame within still_frame_ms),
//     plus "new, half resolution" (moving frames rendered at 50 % per axis), without and with EDL.
// A frame = update() until Qt reports the frame swapped: VTK's render, the blit, Qt's composition.
// Needs an OpenGL display (xvfb-run -a with QT_QPA_PLATFORM=xcb gives Mesa llvmpipe — software
// rendering, far below a GPU).
//  3. with --load N: opening an N-point PLY file, "old" = read on the GUI thread (readCloud, then
//     appendPoints) against "new" = CloudLoader (read on a worker thread while the GUI's event
//     loop runs a 10 ms heartbeat, then appendPoints on the GUI thread): how long the GUI is
//     blocked at most (the longest gap between heartbeats) and in total.
// Usage: cloud_view_bench [--points N[,N...]] [--seconds S] [--size WxH] [--load N]. Prints,
// asserts nothing.
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <QTemporaryDir>

#include "kestrel/widgets/cloud_file.h"
#include "kestrel/widgets/cloud_loader.h"
#include "kestrel/widgets/cloud_lod.h"

#include "kestrel/widgets/cloud_view.h"

using kestrel::widgets::CloudPoint;
using kestrel::widgets::CloudView;

namespace {

struct Options {
    std::vector<std::size_t> points{100'000, 1'000'000, 5'000'000};
    double seconds = 3.0;
    int width = 1280, height = 720;
    std::size_t load = 0;  // --load N: the file-opening comparison only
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

// Waits for the next swapped frame after update(); false after 20 s without one.
bool nextFrame(CloudView& view) {
    QEventLoop loop;
    bool swapped = false;
    const auto c = QObject::connect(&view, &QOpenGLWidget::frameSwapped, &loop, [&] {
        swapped = true;
        loop.quit();
    });
    QTimer guard;
    guard.setSingleShot(true);
    QObject::connect(&guard, &QTimer::timeout, &loop, &QEventLoop::quit);
    guard.start(20000);
    view.update();
    loop.exec();
    QObject::disconnect(c);
    return swapped;
}

struct Orbit {
    int frames = 0;
    double fps = 0;
    double mean_drawn = 0;
    double mean_frame_ms = 0;
};

// Orbits for `seconds` and at least `min_frames` (but at most 4·seconds), one 1° step per frame.
Orbit orbitFor(CloudView& view, double seconds, int min_frames = 0) {
    QElapsedTimer timer;
    int frames = 0;
    double drawn = 0, ms = 0;
    timer.start();
    while (timer.elapsed() < seconds * 1000 ||
           (frames < min_frames && timer.elapsed() < 4 * seconds * 1000)) {
        view.setCameraPose(kestrel::widgets::orbit(view.cameraPose(), 1.0, 0.0));
        if (!nextFrame(view)) break;
        ++frames;
        drawn += double(view.lastFrame().drawn);
        ms += view.lastFrame().frame_ms;
    }
    Orbit o;
    o.frames = frames;
    o.fps = frames / (timer.elapsed() / 1000.0);
    if (frames > 0) {
        o.mean_drawn = drawn / frames;
        o.mean_frame_ms = ms / frames;
    }
    return o;
}

void printStage(const char* what, const CloudView::FrameStats& f) {
    std::printf(
        "    %-34s render %7.1f  blit %5.1f  compose+swap %6.1f  frame %7.1f ms  (%zu drawn)\n",
        what, f.render_ms, f.blit_ms, std::max(0.0, f.frame_ms - f.render_ms - f.blit_ms),
        f.frame_ms, f.drawn);
}

// One profiled still frame (glFinish between stages) with the view as it is.
CloudView::FrameStats stillFrame(CloudView& view) {
    view.setFrameProfiling(true);
    nextFrame(view);
    view.setFrameProfiling(false);
    return view.lastFrame();
}

// The pre-round-5 level of detail: every 2^k-th point within 10⁶, EDL kept while moving.
CloudView::InteractiveQuality oldQuality(std::size_t n) {
    std::size_t stride = 1;
    while ((n + stride - 1) / stride > 1'000'000)
        stride *= 2;
    CloudView::InteractiveQuality q;
    q.adaptive_budget = false;
    q.edl_while_moving = true;
    q.budget.initial_points = (n + stride - 1) / stride;
    q.budget.min_points = 1;
    q.still_frame_ms = 0;  // the refined frame draws every point, however long it takes
    return q;
}

// Section 3 (see the top).
int benchLoad(const Options& opt) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cloud.ply"));
    std::string why;
    if (!kestrel::widgets::writeCloud(path.toStdString(), kestrel::widgets::CloudFormat::Ply,
                                      makeCloud(opt.load), &why)) {
        std::fprintf(stderr, "%s\n", why.c_str());
        return 1;
    }
    std::printf("cloud_view_bench --load: %zu points, PLY %.0f MB\n", opt.load,
                double(QFileInfo(path).size()) / 1e6);
    {
        CloudView view;
        view.resize(opt.width, opt.height);
        view.show();
        nextFrame(view);
        QElapsedTimer t;
        t.start();
        const auto pts = kestrel::widgets::readCloud(path.toStdString(), &why);
        const double read_ms = double(t.nsecsElapsed()) / 1e6;
        view.appendPoints(*pts);
        const double total_ms = double(t.nsecsElapsed()) / 1e6;
        std::printf(
            "  old (GUI thread): GUI blocked %.0f ms in one piece (read %.0f, append %.0f)\n",
            total_ms, read_ms, total_ms - read_ms);
    }
    {
        CloudView view;
        view.resize(opt.width, opt.height);
        view.show();
        nextFrame(view);
        kestrel::widgets::CloudLoader loader;
        QEventLoop loop;
        QElapsedTimer t, beat;
        double longest_gap_ms = 0, read_ms = 0, append_ms = 0;
        int beats = 0;
        QTimer heartbeat;
        heartbeat.setInterval(10);
        QObject::connect(&heartbeat, &QTimer::timeout, [&] {
            longest_gap_ms = std::max(longest_gap_ms, double(beat.nsecsElapsed()) / 1e6);
            beat.restart();
            ++beats;
        });
        QObject::connect(&loader, &kestrel::widgets::CloudLoader::loaded,
                         [&](const QString&, const std::vector<CloudPoint>& pts) {
                             read_ms = double(t.nsecsElapsed()) / 1e6;
                             QElapsedTimer a;
                             a.start();
                             view.appendPoints(pts);
                             append_ms = double(a.nsecsElapsed()) / 1e6;
                             loop.quit();
                         });
        QObject::connect(&loader, &kestrel::widgets::CloudLoader::failed,
                         [&](const QString&, const QString& e) {
                             std::fprintf(stderr, "%s\n", qPrintable(e));
                             loop.quit();
                         });
        t.start();
        beat.start();
        heartbeat.start();
        loader.start(path);
        loop.exec();
        std::printf(
            "  new (CloudLoader): read %.0f ms off the GUI thread, the GUI's longest stall "
            "meanwhile %.0f ms (%d heartbeats of 10 ms); then append %.0f ms on the GUI thread\n",
            read_ms, longest_gap_ms, beats, append_ms);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
    Options opt;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--points" && i + 1 < argc) {
            opt.points.clear();
            std::string list = argv[++i];
            for (std::size_t pos = 0; pos <= list.size();) {
                const std::size_t comma = std::min(list.find(',', pos), list.size());
                opt.points.push_back(std::stoul(list.substr(pos, comma - pos)));
                pos = comma + 1;
            }
        } else if (a == "--seconds" && i + 1 < argc) {
            opt.seconds = std::stod(argv[++i]);
        } else if (a == "--load" && i + 1 < argc) {
            opt.load = std::stoul(argv[++i]);
        } else if (a == "--size" && i + 1 < argc) {
            if (std::sscanf(argv[++i], "%dx%d", &opt.width, &opt.height) != 2) return 2;
        } else {
            std::fprintf(stderr,
                         "usage: cloud_view_bench [--points N[,N...]] [--seconds S] [--size WxH] "
                         "[--load N]\n");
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
    if (opt.load > 0) return benchLoad(opt);
    std::printf("cloud_view_bench: %dx%d, %.1f s per orbit\n", opt.width, opt.height, opt.seconds);
    {
        CloudView view;
        view.resize(opt.width, opt.height);
        view.show();
        nextFrame(view);
        if (QOpenGLContext* c = view.context())
            std::printf("  GL: %s\n", reinterpret_cast<const char*>(
                                          c->functions()->glGetString(0x1F01 /*GL_RENDERER*/)));
        std::printf("  empty view (the fixed cost of a frame), still:\n");
        view.setEyeDomeLighting(false);
        printStage("EDL off", stillFrame(view));
        view.setEyeDomeLighting(true);
        printStage("EDL on", stillFrame(view));
    }
    for (const std::size_t n : opt.points) {
        CloudView view;
        view.resize(opt.width, opt.height);
        view.show();
        nextFrame(view);
        QElapsedTimer t;
        t.start();
        view.appendPoints(makeCloud(n));
        const double append_ms = double(t.elapsed());
        view.setCameraPreset(kestrel::widgets::CameraPreset::Perspective);
        std::printf("\n  %zu points (append %.0f ms), still frames:\n", n, append_ms);
        view.setEyeDomeLighting(false);
        printStage("first frame (upload), EDL off", stillFrame(view));
        printStage("EDL off, point size 2", stillFrame(view));
        view.setEyeDomeLighting(true);
        printStage("EDL on", stillFrame(view));
        view.setEyeDomeLighting(false);
        view.setPointSize(1);
        stillFrame(view);  // the property changed: VTK rebuilds the buffers once
        printStage("point size 1", stillFrame(view));
        view.setPointSize(4);
        stillFrame(view);
        printStage("point size 4", stillFrame(view));
        view.setPointSize(2);
        view.setColourMode(CloudView::ColourMode::Flat);
        printStage("flat colour (first: re-upload)", stillFrame(view));
        printStage("flat colour", stillFrame(view));
        view.setColourMode(CloudView::ColourMode::Height);
        stillFrame(view);

        std::printf("  orbiting, then released (EDL on at rest):\n");
        view.setEyeDomeLighting(true);
        struct Case {
            const char* name;
            CloudView::InteractiveQuality quality;
        };
        CloudView::InteractiveQuality half;
        half.moving_render_scale = 0.5;
        CloudView::InteractiveQuality half_edl = half;
        half_edl.edl_while_moving = true;
        for (const Case& c :
             {Case{"old", oldQuality(n)}, Case{"new", CloudView::InteractiveQuality{}},
              Case{"new, half resolution", half}, Case{"new, half resolution + EDL", half_edl}}) {
            view.setInteractiveQuality(c.quality);
            view.setInteracting(true);
            // The adaptive budget settles (a few frames); then the figures.
            const Orbit settle = orbitFor(view, std::min(1.0, opt.seconds), 8);
            const Orbit o = orbitFor(view, opt.seconds);
            QElapsedTimer rest;
            rest.start();
            view.setInteracting(false);
            nextFrame(view);
            const double refined_ms = double(rest.nsecsElapsed()) / 1e6;
            const std::size_t refined_drawn = view.lastFrame().drawn;
            std::printf(
                "    %-27s %6.1f fps orbiting (frame %6.1f ms, %8.0f drawn, budget %zu; "
                "settling %d frames at %.1f fps); refined still frame %6.0f ms after "
                "release (%zu of %zu points)\n",
                c.name, o.fps, o.mean_frame_ms, o.mean_drawn, view.interactivePointBudget(),
                settle.frames, settle.fps, refined_ms, refined_drawn, view.pointCount());
        }
    }
    return 0;
}
