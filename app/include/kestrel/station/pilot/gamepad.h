// Gamepad: the operator's game controller through SDL2's GameController API, polled on a QTimer
// (100 Hz) in the GUI thread. No settings page is needed: the first controller plugged in (or
// present at start) is used; hot-plug is followed (SDL_CONTROLLERDEVICEADDED/REMOVED).
//
// Layout (README "Gamepad", Help → Gamepad layout), SDL's names for an Xbox-style pad:
//   left stick            lateral velocity (forward/back, left/right)  — velocity mode
//   right stick           climb/descend (up/down), yaw (left/right)    — velocity mode
//   Y (north)             take off          B (east)   land
//   A (south)             hold              X (west)   switch velocity / position control
//   D-pad left / right    rotate +90° / -90° (anticlockwise / clockwise)
//   D-pad up / down       height +0.25 m / -0.25 m
//   LB + RB + Start, held 1 s together: emergency stop (the only way; no single button does it)
// Sticks are shaped (deadzone, expo: stick_shaping.h) and reported by sticksChanged() when the
// shaped value changes; GamepadPilot turns them into VEL/HOLD.
//
// SDL is initialised with SDL_INIT_GAMECONTROLLER only (no video; works headless). SDL's event
// queue is process-wide: keep one Gamepad per process. GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>

#include "kestrel/station/pilot/gamepad_pilot.h"
#include "kestrel/station/pilot/stick_shaping.h"

struct _SDL_GameController;

namespace kestrel::station {

enum class GamepadAction {
    TakeOff,
    Land,
    Hold,
    ToggleVelocityMode,
    RotateLeft,
    RotateRight,
    HeightUp,
    HeightDown
};

struct GamepadConfig {
    StickShapingConfig shaping;
    int poll_hz = 100;
    std::chrono::milliseconds estop_hold{1000};  // LB + RB + Start held this long
};

class Gamepad : public QObject {
    Q_OBJECT
  public:
    explicit Gamepad(GamepadConfig config = {}, QObject* parent = nullptr);
    ~Gamepad() override;

    bool available() const { return sdl_ok_; }  // SDL's game controller subsystem started
    QString initError() const { return init_error_; }
    bool connected() const { return controller_ != nullptr; }
    QString name() const { return name_; }
    StickState sticks() const { return sticks_; }

    // Takes effect at the next poll. Invalid values are refused (false) and nothing changes.
    bool setShaping(const StickShapingConfig& shaping);
    const GamepadConfig& config() const { return config_; }

    void poll();  // one SDL pump: events, then the sticks; the timer calls it

  signals:
    void attached(const QString& name);
    void detached(const QString& name);
    void sticksChanged(const kestrel::station::StickState& sticks);
    void action(kestrel::station::GamepadAction action);
    void estopChord();  // LB + RB + Start held for estop_hold

  private:
    void open(int device_index);
    void closeController();
    void onButton(int button);
    void readSticks();
    void checkChord();

    GamepadConfig config_;
    bool sdl_ok_ = false;
    QString init_error_;
    _SDL_GameController* controller_ = nullptr;
    int instance_id_ = -1;
    QString name_;
    StickState sticks_;
    QTimer timer_;
    QElapsedTimer chord_since_;
    bool chord_fired_ = false;
};

}  // namespace kestrel::station
