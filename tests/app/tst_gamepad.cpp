// Gamepad: pure stick shaping, GamepadPilot's VEL stream / HOLD rules, and the whole path
// SDL virtual joystick → Gamepad → GamepadPilot → CommandSender → Link (VEL at ~25 Hz while
// deflected, HOLD once on centre, buttons, the emergency-stop chord, HOLD + Warning on unplug).
// No real device: SDL_JoystickAttachVirtualEx with SDL_VIDEODRIVER=dummy.
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <SDL.h>

#include "kestrel/station/main_window.h"
#include "kestrel/station/pilot/gamepad.h"
#include "kestrel/station/pilot/gamepad_pilot.h"
#include "kestrel/station/pilot/station_controls.h"
#include "kestrel/station/pilot/stick_shaping.h"
#include "kestrel/widgets/message_log_view.h"
#include "recording_link.h"

using namespace kestrel::station;

namespace {

// A virtual game controller with every SDL button and axis, named "Kestrel test pad".
class VirtualPad {
  public:
    VirtualPad() {
        SDL_InitSubSystem(SDL_INIT_JOYSTICK);
        SDL_VirtualJoystickDesc desc{};
        desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
        desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
        desc.naxes = SDL_CONTROLLER_AXIS_MAX;
        desc.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
        desc.axis_mask = (1u << SDL_CONTROLLER_AXIS_MAX) - 1u;
        desc.button_mask = (1u << SDL_CONTROLLER_BUTTON_MAX) - 1u;
        desc.name = "Kestrel test pad";
        index_ = SDL_JoystickAttachVirtualEx(&desc);
        if (index_ >= 0) joystick_ = SDL_JoystickOpen(index_);
    }
    ~VirtualPad() {
        detach();
        SDL_QuitSubSystem(SDL_INIT_JOYSTICK);
    }
    bool ok() const { return joystick_ != nullptr; }
    void axis(SDL_GameControllerAxis a, Sint16 v) { SDL_JoystickSetVirtualAxis(joystick_, a, v); }
    void button(SDL_GameControllerButton b, bool down) {
        SDL_JoystickSetVirtualButton(joystick_, b, down ? 1 : 0);
    }
    void detach() {
        if (!joystick_) return;
        SDL_JoystickClose(joystick_);
        joystick_ = nullptr;
        // The device index may have moved; find ours among the virtual ones.
        for (int i = 0; i < SDL_NumJoysticks(); ++i) {
            if (SDL_JoystickIsVirtual(i)) {
                SDL_JoystickDetachVirtual(i);
                break;
            }
        }
    }

  private:
    int index_ = -1;
    SDL_Joystick* joystick_ = nullptr;
};

int logCount(const MainWindow& w, kestrel::widgets::MessageLevel level, const QString& source) {
    int n = 0;
    const auto* m = w.messageLog()->model();
    for (int r = 0; r < m->rowCount(); ++r)
        n += m->entry(r).level == level && m->entry(r).source == source;
    return n;
}

}  // namespace

class TestGamepad : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qputenv("SDL_VIDEODRIVER", "dummy");
    }

    void shapingDeadzoneAndExpo() {
        const StickShapingConfig c{0.1, 0.5};
        QVERIFY(!validate(c));
        QCOMPARE(shapeAxis(0.0, c), 0.0);
        QCOMPARE(shapeAxis(0.1, c), 0.0);
        QCOMPARE(shapeAxis(-0.09, c), 0.0);
        QCOMPARE(shapeAxis(1.0, c), 1.0);
        QCOMPARE(shapeAxis(-1.0, c), -1.0);
        QCOMPARE(shapeAxis(3.0, c), 1.0);  // clamped
        // Continuous at the deadzone edge, odd, monotonic, and finer than linear near the centre.
        QVERIFY(shapeAxis(0.1001, c) < 0.001);
        QCOMPARE(shapeAxis(-0.6, c), -shapeAxis(0.6, c));
        double last = 0;
        for (int i = 11; i <= 100; ++i) {
            const double v = shapeAxis(i / 100.0, c);
            QVERIFY(v > last);
            last = v;
        }
        const double r = (0.55 - 0.1) / 0.9;  // 0.5
        QCOMPARE(shapeAxis(0.55, c), 0.5 * r + 0.5 * r * r * r);
        QCOMPARE(shapeAxis(0.55, {0.1, 0.0}), r);  // expo 0: linear beyond the deadzone
        QCOMPARE(axisFromSdl(-32768), -1.0);
        QCOMPARE(axisFromSdl(32767), 1.0);
        QVERIFY(validate({0.6, 0.2}).has_value());
        QVERIFY(validate({0.1, -0.1}).has_value());
        QVERIFY(validate({0.1, 0.1}) == std::nullopt);
    }

    void pilotStreamsAndHolds() {
        GamepadPilot pilot;
        QStringList lines;
        connect(&pilot, &GamepadPilot::command, this, [&](const QString& l) { lines << l; });
        // Full forward on the left stick, right stick half right.
        pilot.setSticks({0.0, 1.0, 0.5, 0.0});
        QCOMPARE(lines, QStringList{QStringLiteral("VEL 0.50 0.00 0.00 -22.5")});  // at once
        QVERIFY(pilot.streaming());
        QTRY_VERIFY_WITH_TIMEOUT(lines.size() >= 4, 2000);
        pilot.setSticks({});
        QVERIFY(!pilot.streaming());
        QCOMPARE(lines.back(), QStringLiteral("HOLD"));
        const qsizetype n = lines.size();
        QTest::qWait(120);
        QCOMPARE(lines.size(), n);  // stopped: nothing after the HOLD
        pilot.setSticks({});        // still centred: no second HOLD
        QCOMPARE(lines.size(), n);
        // Left stick right → vy negative (vy is positive left); right stick up → climb.
        lines.clear();
        pilot.setSticks({1.0, 0.0, 0.0, 1.0});
        QCOMPARE(lines.first(), QStringLiteral("VEL 0.00 -0.50 0.30 0.0"));
        // Position mode: streaming stops with one HOLD, deflection sends nothing.
        pilot.setVelocityMode(false);
        QCOMPARE(lines.back(), QStringLiteral("HOLD"));
        lines.clear();
        pilot.setSticks({0.5, 0.5, 0, 0});
        QTest::qWait(100);
        QVERIFY(lines.isEmpty());
        // Back to velocity mode with the stick still deflected: streaming resumes.
        pilot.setVelocityMode(true);
        QVERIFY(pilot.streaming());
        lines.clear();
        pilot.detached();
        QCOMPARE(lines, QStringList{QStringLiteral("HOLD")});
        QVERIFY(!pilot.streaming());
    }

    void virtualJoystickEndToEnd() {
        RecordingLink link;
        link.setConnected(true);
        MainWindow w(link);
        QVERIFY(w.gamepad());
        if (!w.gamepad()->available()) QSKIP("SDL game controller subsystem unavailable");
        QSignalSpy attached(w.gamepad(), &Gamepad::attached);
        VirtualPad pad;
        QVERIFY2(pad.ok(), SDL_GetError());
        QTRY_COMPARE_WITH_TIMEOUT(attached.count(), 1, 3000);
        QVERIFY(w.gamepad()->connected());
        QCOMPARE(w.gamepad()->name(), QStringLiteral("Kestrel test pad"));
        QVERIFY(link.sent.isEmpty());  // centred: nothing streamed

        // Left stick fully forward (SDL: up is negative): VEL vx = +0.50 at ~25 Hz.
        pad.axis(SDL_CONTROLLER_AXIS_LEFTY, -32768);
        QTRY_VERIFY_WITH_TIMEOUT(!link.sentVerb("VEL").isEmpty(), 2000);
        const qsizetype start = link.sent.size();
        const qint64 t0 = link.sent_ms.back();
        QTest::qWait(1000);
        QVERIFY(link.sentVerb("HOLD").isEmpty());
        const QStringList vel = link.sent.mid(start);
        const qint64 span = link.sent_ms.back() - t0;
        for (const QString& l : vel)
            QCOMPARE(l, QStringLiteral("VEL 0.50 0.00 0.00 0.0"));
        // 25 Hz nominal: allow a loaded machine its jitter, but not a different rate.
        const double hz = 1000.0 * static_cast<double>(vel.size()) / static_cast<double>(span);
        qInfo("VEL stream: %lld lines over %lld ms = %.1f Hz", static_cast<long long>(vel.size()),
              static_cast<long long>(span), hz);
        QVERIFY2(hz > 15 && hz < 30, qPrintable(QString::number(hz)));

        // Centred again: one HOLD, then silence.
        pad.axis(SDL_CONTROLLER_AXIS_LEFTY, 0);
        QTRY_COMPARE_WITH_TIMEOUT(link.sentVerb("HOLD").size(), 1, 2000);
        QCOMPARE(link.sent.back(), QStringLiteral("HOLD"));
        const qsizetype after_hold = link.sent.size();
        QTest::qWait(150);
        QCOMPARE(link.sent.size(), after_hold);

        // A small deflection inside the deadzone is "centred".
        pad.axis(SDL_CONTROLLER_AXIS_RIGHTX, 2000);
        QTest::qWait(100);
        QCOMPARE(link.sent.size(), after_hold);
        pad.axis(SDL_CONTROLLER_AXIS_RIGHTX, 0);

        // Buttons: Y = take off, A = hold, X = switch velocity/position control.
        link.sent.clear();
        pad.button(SDL_CONTROLLER_BUTTON_Y, true);
        QTRY_COMPARE_WITH_TIMEOUT(link.sent, QStringList{QStringLiteral("TAKEOFF 1.00")}, 2000);
        pad.button(SDL_CONTROLLER_BUTTON_Y, false);
        pad.button(SDL_CONTROLLER_BUTTON_X, true);
        QTRY_VERIFY_WITH_TIMEOUT(!w.controls().velocityMode(), 2000);
        pad.button(SDL_CONTROLLER_BUTTON_X, false);
        pad.button(SDL_CONTROLLER_BUTTON_DPAD_LEFT, true);
        QTRY_COMPARE_WITH_TIMEOUT(link.sent.back(), QStringLiteral("ROTATE 90.0"), 2000);
        pad.button(SDL_CONTROLLER_BUTTON_DPAD_LEFT, false);
        // In position control the sticks send nothing.
        link.sent.clear();
        pad.axis(SDL_CONTROLLER_AXIS_LEFTX, 32767);
        QTest::qWait(100);
        QVERIFY(link.sent.isEmpty());
        pad.axis(SDL_CONTROLLER_AXIS_LEFTX, 0);
        QTest::qWait(50);

        // Emergency stop: only the chord LB + RB + Start held 1 s; shoulders alone do nothing.
        pad.button(SDL_CONTROLLER_BUTTON_LEFTSHOULDER, true);
        pad.button(SDL_CONTROLLER_BUTTON_RIGHTSHOULDER, true);
        QTest::qWait(100);
        QVERIFY(link.sent.isEmpty());
        pad.button(SDL_CONTROLLER_BUTTON_START, true);
        QTest::qWait(500);
        QVERIFY(link.sentVerb("ESTOP").isEmpty());  // not yet held long enough
        QTRY_COMPARE_WITH_TIMEOUT(link.sentVerb("ESTOP"), QStringList{"ESTOP CONFIRM"}, 3000);
        QTest::qWait(200);
        QCOMPARE(link.sentVerb("ESTOP").size(), 1);  // once per hold
        for (auto b : {SDL_CONTROLLER_BUTTON_LEFTSHOULDER, SDL_CONTROLLER_BUTTON_RIGHTSHOULDER,
                       SDL_CONTROLLER_BUTTON_START})
            pad.button(b, false);

        // Unplug while streaming: HOLD once and a Warning from the Gamepad.
        w.controls().setVelocityMode(true);
        pad.axis(SDL_CONTROLLER_AXIS_RIGHTY, -32768);
        QTRY_VERIFY_WITH_TIMEOUT(link.sent.back().startsWith(QStringLiteral("VEL 0.00 0.00 0.30")),
                                 2000);
        link.sent.clear();
        QSignalSpy detached(w.gamepad(), &Gamepad::detached);
        pad.detach();
        QTRY_COMPARE_WITH_TIMEOUT(detached.count(), 1, 3000);
        QCOMPARE(link.sentVerb("HOLD").size(), 1);
        QCOMPARE(link.sent.back(), QStringLiteral("HOLD"));
        QVERIFY(!w.gamepad()->connected());
        QCOMPARE(logCount(w, kestrel::widgets::MessageLevel::Warning, QStringLiteral("Gamepad")),
                 1);
        const qsizetype n = link.sent.size();
        QTest::qWait(150);
        QCOMPARE(link.sent.size(), n);  // no VEL after the unplug
    }
};

QTEST_MAIN(TestGamepad)
#include "tst_gamepad.moc"
