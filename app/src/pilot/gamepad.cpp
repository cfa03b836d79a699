#include "kestrel/station/pilot/gamepad.h"

#include <SDL.h>

namespace kestrel::station {

Gamepad::Gamepad(GamepadConfig config, QObject* parent) : QObject(parent), config_(config) {
    // Events must flow although SDL owns no window (the station's windows are Qt's).
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    // SDL would catch SIGINT/SIGTERM itself (as an SDL_QUIT event nobody here reads), and the
    // station would no longer end on them: the station handles them (quit_signals.h).
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
        init_error_ = QString::fromUtf8(SDL_GetError());
        return;
    }
    sdl_ok_ = true;
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(1000 / std::max(1, config_.poll_hz));
    connect(&timer_, &QTimer::timeout, this, &Gamepad::poll);
    timer_.start();
}

Gamepad::~Gamepad() {
    if (!sdl_ok_) return;
    closeController();
    SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

bool Gamepad::setShaping(const StickShapingConfig& shaping) {
    if (validate(shaping)) return false;
    config_.shaping = shaping;
    return true;
}

void Gamepad::open(int device_index) {
    if (controller_ || !SDL_IsGameController(device_index)) return;
    controller_ = SDL_GameControllerOpen(device_index);
    if (!controller_) return;
    instance_id_ = SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(controller_));
    const char* n = SDL_GameControllerName(controller_);
    name_ = n ? QString::fromUtf8(n) : tr("game controller");
    chord_fired_ = false;
    chord_since_.invalidate();
    emit attached(name_);
}

void Gamepad::closeController() {
    if (!controller_) return;
    SDL_GameControllerClose(controller_);
    controller_ = nullptr;
    instance_id_ = -1;
}

void Gamepad::poll() {
    if (!sdl_ok_) return;
    SDL_Event event;
    while (SDL_PollEvent(&event)) {
        switch (event.type) {
            case SDL_CONTROLLERDEVICEADDED:
                open(event.cdevice.which);  // a device index
                break;
            case SDL_CONTROLLERDEVICEREMOVED:
                if (controller_ && event.cdevice.which == instance_id_) {
                    const QString gone = name_;
                    closeController();
                    sticks_ = {};
                    emit detached(gone);
                    // Another pad still plugged in takes over.
                    for (int i = 0; i < SDL_NumJoysticks(); ++i)
                        open(i);
                }
                break;
            case SDL_CONTROLLERBUTTONDOWN:
                if (controller_ && event.cbutton.which == instance_id_)
                    onButton(event.cbutton.button);
                break;
            default:
                break;
        }
    }
    if (!controller_) return;
    readSticks();
    checkChord();
}

void Gamepad::onButton(int button) {
    switch (button) {
        case SDL_CONTROLLER_BUTTON_Y:
            emit action(GamepadAction::TakeOff);
            break;
        case SDL_CONTROLLER_BUTTON_B:
            emit action(GamepadAction::Land);
            break;
        case SDL_CONTROLLER_BUTTON_A:
            emit action(GamepadAction::Hold);
            break;
        case SDL_CONTROLLER_BUTTON_X:
            emit action(GamepadAction::ToggleVelocityMode);
            break;
        case SDL_CONTROLLER_BUTTON_DPAD_LEFT:
            emit action(GamepadAction::RotateLeft);
            break;
        case SDL_CONTROLLER_BUTTON_DPAD_RIGHT:
            emit action(GamepadAction::RotateRight);
            break;
        case SDL_CONTROLLER_BUTTON_DPAD_UP:
            emit action(GamepadAction::HeightUp);
            break;
        case SDL_CONTROLLER_BUTTON_DPAD_DOWN:
            emit action(GamepadAction::HeightDown);
            break;
        default:
            break;  // shoulders and Start only count as the emergency-stop chord
    }
}

void Gamepad::readSticks() {
    const auto axis = [this](SDL_GameControllerAxis a) {
        return shapeAxis(axisFromSdl(SDL_GameControllerGetAxis(controller_, a)), config_.shaping);
    };
    StickState s;
    s.left_x = axis(SDL_CONTROLLER_AXIS_LEFTX);
    s.left_y = -axis(SDL_CONTROLLER_AXIS_LEFTY);  // SDL: down is positive
    s.right_x = axis(SDL_CONTROLLER_AXIS_RIGHTX);
    s.right_y = -axis(SDL_CONTROLLER_AXIS_RIGHTY);
    // Normalise -0 so a centred stick compares equal to the centre.
    for (double* v : {&s.left_x, &s.left_y, &s.right_x, &s.right_y})
        if (*v == 0.0) *v = 0.0;
    if (s == sticks_) return;
    sticks_ = s;
    emit sticksChanged(sticks_);
}

void Gamepad::checkChord() {
    const bool held =
        SDL_GameControllerGetButton(controller_, SDL_CONTROLLER_BUTTON_LEFTSHOULDER) &&
        SDL_GameControllerGetButton(controller_, SDL_CONTROLLER_BUTTON_RIGHTSHOULDER) &&
        SDL_GameControllerGetButton(controller_, SDL_CONTROLLER_BUTTON_START);
    if (!held) {
        chord_since_.invalidate();
        chord_fired_ = false;
        return;
    }
    if (!chord_since_.isValid()) chord_since_.start();
    if (!chord_fired_ && chord_since_.elapsed() >= config_.estop_hold.count()) {
        chord_fired_ = true;  // once per hold: release and hold again to repeat
        emit estopChord();
    }
}

}  // namespace kestrel::station
