// MainWindow: the station's window (seed Fig. 5.17 layout). Upper half, left to right: artificial
// horizon, height slider, the three warning lights, the map with its toolbar, and a column with
// the connection indicator, the vehicle controls and the telemetry numbers; lower half: message
// log and RLLC console side by side. A vertical splitter between the halves (and one between log
// and console, one between the instruments and the map) lets the operator resize them.
//
// Instruments are fed from TEL: horizon (roll, -pitch: horizon_attitude.h, yaw), height slider
// (z, tz), map (x, y, yaw; target tx, ty). Every message-log entry also lights its warning light;
// clicking a light selects that level's tab in the log and highlights those messages. A confirmed
// map click plans a route to (x, y, <current target height>) (RoutePlannerFeed: `PLAN`, then
// `FOLLOW` for a straight line or after the Fly route of the confirmation bar above the map; a
// plain `GOTO` to a daemon without PLAN); a confirmed height-slider target sends
// `GOTO tx ty h` when airborne, and while landed (or before any TEL) becomes the take-off height.
//
// Commands: every button, shortcut (Help → Keyboard shortcuts), gamepad input and typed console
// line goes over the Link as its RLLC line through one CommandSender. Every refusal (an ERR
// reply) and every command that could not be sent shows why: in the status bar and as a message
// log entry from source "RLLC" (repeats of the same refusal within 2 s are counted, not repeated:
// a 25 Hz VEL stream would otherwise flood the log). Nothing is shown as done before its OK.
//
// Gamepad: one Gamepad (SDL) + GamepadPilot, active without opening any settings page; unplugging
// sends HOLD and logs a Warning (source "Gamepad").
//
// Devices: View ▸ Devices shows a dock (bottom, hidden at start) with widgets::DevicesView, fed by
// a DeviceFeed that polls `STATUS` once a second only while the dock is visible and the link is
// Connected. That periodic exchange is kept out of the RLLC console (DeviceFeed::isOwnTraffic);
// a STATUS the operator types, and its reply, show there as usual.
//
// Replay (a ReplayLink: LinkStatus::replay set): the connection indicator says "Replay: <log>",
// the title "replay of <log>"; every vehicle command is off — the StationControls actions (so
// buttons, keys and gamepad actions), the pilot seat, map clicks, the height slider's input, the
// console's command line, Connect/Disconnect — and the window sends nothing (command() drops
// anything still emitted). Messages and console lines show the link's lineTime(): the time they
// were recorded.
//
// Language: Language menu and setLanguage(); every text is set in retranslateUi(), called again on
// QEvent::LanguageChange.
//
// Persisted in QSettings: window geometry, splitter states, message filters (messages/filters),
// gamepad deadzone/expo (gamepad/*), language (ui/language), last connect address (connect/*).
// It does not own the Link. GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QMainWindow>

#include <memory>

#include "kestrel/station/link/link.h"

class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QSplitter;

namespace kestrel::widgets {
class ArtificialHorizon;
class ConnectionIndicator;
class DevicesView;
class HeightSlider;
class MapToolbar;
class MapView;
class MessageLogView;
class RllcConsole;
class RouteConfirmBar;
class WarningLights;
}  // namespace kestrel::widgets

namespace kestrel::station {

class CommandSender;
class ControlPanel;
class DeviceFeed;
class Gamepad;
class GamepadPilot;
class StationControls;
class PilotSeatControls;
class RoutePlannerFeed;
class FlightLogMenu;
class InspectorWindow;
class TelemetryPanel;
class Translations;

struct MainWindowOptions {
    bool gamepad = true;  // poll SDL for a game controller
};

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(Link& link, QWidget* parent = nullptr, MainWindowOptions options = {});
    ~MainWindow() override;

    widgets::RllcConsole* console() const { return console_; }
    widgets::MessageLogView* messageLog() const { return log_; }
    widgets::ConnectionIndicator* indicator() const { return indicator_; }
    TelemetryPanel* telemetry() const { return telemetry_; }
    widgets::ArtificialHorizon* horizon() const { return horizon_; }
    widgets::HeightSlider* heightSlider() const { return height_; }
    widgets::WarningLights* lights() const { return lights_; }
    widgets::MapView* map() const { return map_; }
    widgets::MapToolbar* mapToolbar() const { return map_toolbar_; }
    widgets::RouteConfirmBar* routeBar() const { return route_bar_; }
    RoutePlannerFeed& routes() const { return *routes_; }
    InspectorWindow* inspector() const { return inspector_; }
    StationControls& controls() const { return *controls_; }
    ControlPanel* controlPanel() const { return control_panel_; }
    CommandSender& sender() const { return *sender_; }
    Gamepad* gamepad() const { return gamepad_.get(); }  // null without the gamepad option
    GamepadPilot& pilot() const { return *pilot_; }
    Translations& translations() const { return *translations_; }
    QMenu* languageMenu() const { return language_menu_; }
    QMenu* vehicleMenu() const { return vehicle_menu_; }
    QMenu* viewMenu() const { return view_menu_; }
    QDockWidget* devicesDock() const { return devices_dock_; }
    widgets::DevicesView* devices() const { return devices_; }
    DeviceFeed& deviceFeed() const { return *device_feed_; }

    // A station-side event for the message log (source "Station").
    void report(rllc::Level level, const QString& text);
    // A log entry from another station component ("RLLC" for refusals, "Gamepad").
    void report(rllc::Level level, const QString& source, const QString& text);

    // Switches the interface language (en, de, fr) and remembers it; false for an unknown code.
    bool setLanguage(const QString& code);

    void saveSettings() const;

    // Client→server verbs of the protocol, after login (what the console completes).
    static QStringList consoleVerbs();
    // verb → "GOTO <x:m> <y:m> <z:m> — fly to a world position", from rllc::verbTable().
    static QHash<QString, QString> verbHints();

  protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;

  private:
    void buildMenus();
    void retranslateUi();
    void connectGamepad();
    void onStatus(const LinkStatus& status);
    void onCommand(const QString& line);
    void command(const QString& line);  // a vehicle command: to the sender unless replaying
    void setReplayMode(bool on);
    void retranslateReplay();
    void onRefused(const QString& command, const QString& code, const QString& reason);
    void onNotSent(const QString& command, const QString& reason);
    void onTelemetry(const rllc::Telemetry& tel);
    void onHeightRequested(double h_m);
    void addLog(rllc::Level level, const QString& source, const QString& text,
                const QDateTime& time);
    void connectDialog();
    void gamepadSettings();
    void updateTitle();

    Link& link_;
    std::optional<rllc::Role> role_;
    LinkStatus last_status_;
    bool replay_ = false;  // a replay: nothing may be sent (see the header comment)
    widgets::ConnectionIndicator* indicator_ = nullptr;
    TelemetryPanel* telemetry_ = nullptr;
    widgets::MessageLogView* log_ = nullptr;
    widgets::RllcConsole* console_ = nullptr;
    QSplitter* vertical_ = nullptr;
    QSplitter* lower_ = nullptr;
    QSplitter* upper_ = nullptr;
    widgets::ArtificialHorizon* horizon_ = nullptr;
    widgets::HeightSlider* height_ = nullptr;
    widgets::WarningLights* lights_ = nullptr;
    widgets::MapView* map_ = nullptr;
    widgets::MapToolbar* map_toolbar_ = nullptr;
    widgets::RouteConfirmBar* route_bar_ = nullptr;
    RoutePlannerFeed* routes_ = nullptr;
    InspectorWindow* inspector_ = nullptr;
    std::optional<rllc::Telemetry> last_tel_;
    QLabel* status_label_ = nullptr;
    StationControls* controls_ = nullptr;
    PilotSeatControls* seat_ = nullptr;
    FlightLogMenu* flight_logs_ = nullptr;
    ControlPanel* control_panel_ = nullptr;
    CommandSender* sender_ = nullptr;
    class MapFeed* map_feed_ = nullptr;
    QDockWidget* devices_dock_ = nullptr;
    widgets::DevicesView* devices_ = nullptr;
    DeviceFeed* device_feed_ = nullptr;
    std::unique_ptr<Gamepad> gamepad_;
    GamepadPilot* pilot_ = nullptr;
    Translations* translations_ = nullptr;

    // Menus and their own actions (the vehicle actions belong to StationControls).
    QMenu* connection_menu_ = nullptr;
    QMenu* vehicle_menu_ = nullptr;
    QMenu* view_menu_ = nullptr;
    QMenu* settings_menu_ = nullptr;
    QMenu* language_menu_ = nullptr;
    QMenu* help_menu_ = nullptr;
    QAction* connect_action_ = nullptr;
    QAction* disconnect_action_ = nullptr;
    QAction* quit_action_ = nullptr;
    QAction* gamepad_settings_action_ = nullptr;
    QAction* shortcuts_action_ = nullptr;
    QAction* gamepad_help_action_ = nullptr;
    QAction* about_action_ = nullptr;
    QActionGroup* language_group_ = nullptr;

    // The last refusal, to count repeats instead of logging each (see the header comment).
    QString last_refusal_;
    int refusal_repeats_ = 0;
    QElapsedTimer refusal_clock_;
};

}  // namespace kestrel::station
