#include "kestrel/station/main_window.h"

#include "kestrel/station/logs/flight_log_menu.h"
#include "kestrel/station/pilot/device_feed.h"
#include "kestrel/station/pilot/map_feed.h"
#include "kestrel/station/pilot/pilot_seat_controls.h"
#include "kestrel/station/pilot/route_planner_feed.h"

#include <QActionGroup>
#include <QCheckBox>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include <numbers>

#include "kestrel/protocol/key_file.h"
#include "kestrel/protocol/verbs.h"
#include "kestrel/station/help_dialogs.h"
#include "kestrel/station/inspector/inspector_window.h"
#include "kestrel/station/link/command_sender.h"
#include "kestrel/station/link/rllc_commands.h"
#include "kestrel/station/link/tcp_link.h"
#include "kestrel/station/options.h"
#include "kestrel/station/pilot/control_panel.h"
#include "kestrel/station/pilot/gamepad.h"
#include "kestrel/station/pilot/gamepad_pilot.h"
#include "kestrel/station/pilot/gamepad_settings_dialog.h"
#include "kestrel/station/pilot/horizon_attitude.h"
#include "kestrel/station/pilot/pie_eye_telemetry.h"
#include "kestrel/station/pilot/station_controls.h"
#include "kestrel/station/pilot/telemetry_panel.h"
#include "kestrel/station/translations.h"
#include "kestrel/widgets/artificial_horizon.h"
#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/connection_indicator.h"
#include "kestrel/widgets/devices_view.h"
#include "kestrel/widgets/height_slider.h"
#include "kestrel/widgets/map_toolbar.h"
#include "kestrel/widgets/map_view.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/rllc_console.h"
#include "kestrel/widgets/route_confirm_bar.h"
#include "kestrel/widgets/warning_lights.h"

namespace kestrel::station {

namespace {

constexpr qint64 kRefusalRepeatMs = 2000;  // same refusal within this: counted, not logged again

widgets::MessageLevel toWidget(rllc::Level level) {
    switch (level) {
        case rllc::Level::Info:
            return widgets::MessageLevel::Info;
        case rllc::Level::Warning:
            return widgets::MessageLevel::Warning;
        case rllc::Level::Error:
            return widgets::MessageLevel::Error;
        case rllc::Level::Fatal:
            return widgets::MessageLevel::Fatal;
    }
    return widgets::MessageLevel::Info;
}

widgets::ConnectionIndicator::State toWidget(LinkStatus::State state) {
    using W = widgets::ConnectionIndicator::State;
    switch (state) {
        case LinkStatus::State::Disconnected:
            return W::Disconnected;
        case LinkStatus::State::Connecting:
            return W::Connecting;
        case LinkStatus::State::Authenticating:
            return W::Authenticating;
        case LinkStatus::State::Connected:
            return W::Connected;
        case LinkStatus::State::Reconnecting:
            return W::Reconnecting;
        case LinkStatus::State::Failed:
            return W::Failed;
    }
    return W::Disconnected;
}

QString roleName(rllc::Role role) {
    return QString::fromLatin1(rllc::toString(role));
}

QString latin1(std::string_view s) {
    return QString::fromLatin1(s.data(), static_cast<qsizetype>(s.size()));
}

}  // namespace

QStringList MainWindow::consoleVerbs() {
    QStringList verbs;
    for (const rllc::VerbSpec& spec : rllc::verbTable()) {
        // The operator types commands after login; AUTH belongs to the handshake.
        if (spec.direction == rllc::Direction::ServerToClient || spec.before_auth) continue;
        verbs << latin1(spec.verb);
    }
    verbs.sort();
    return verbs;
}

QHash<QString, QString> MainWindow::verbHints() {
    QHash<QString, QString> hints;
    for (const QString& verb : consoleVerbs()) {
        const rllc::VerbSpec* spec = rllc::findVerb(verb.toStdString());
        QString synopsis = verb;
        for (const rllc::FieldSpec& f : spec->fields) {
            QString field = latin1(f.name);
            if (!f.unit.empty()) field += QLatin1Char(':') + latin1(f.unit);
            synopsis += f.optional ? QStringLiteral(" [<%1>]").arg(field)
                                   : QStringLiteral(" <%1>").arg(field);
        }
        // The protocol's own words (English): the wire is not translated.
        hints.insert(verb, QStringLiteral("%1 — %2").arg(synopsis, latin1(spec->summary)));
    }
    return hints;
}

MainWindow::MainWindow(Link& link, QWidget* parent, MainWindowOptions options)
    : QMainWindow(parent), link_(link) {
    translations_ = new Translations(this);
    sender_ = new CommandSender(link_, this);
    controls_ = new StationControls(this);
    seat_ = new PilotSeatControls(this);
    pilot_ = new GamepadPilot(GamepadLimits{}, this);

    indicator_ = new widgets::ConnectionIndicator(this);
    telemetry_ = new TelemetryPanel(this);
    control_panel_ = new ControlPanel(*controls_, this);
    log_ = new widgets::MessageLogView(this);
    console_ = new widgets::RllcConsole(this);
    console_->setVerbs(consoleVerbs());
    console_->setVerbHints(verbHints());

    horizon_ = new widgets::ArtificialHorizon(this);
    height_ = new widgets::HeightSlider(this);
    lights_ = new widgets::WarningLights(this);
    map_ = new widgets::MapView(this);
    map_toolbar_ = new widgets::MapToolbar(map_, this);
    route_bar_ = new widgets::RouteConfirmBar(this);

    auto* instruments = new QWidget(this);
    auto* instruments_layout = new QHBoxLayout(instruments);
    instruments_layout->setContentsMargins(0, 0, 0, 0);
    horizon_->setMinimumSize(200, 200);  // readable ladder and heading tape
    instruments_layout->addWidget(horizon_, 2);
    instruments_layout->addWidget(height_);
    instruments_layout->addWidget(lights_);
    auto* map_box = new QWidget(this);
    auto* map_layout = new QVBoxLayout(map_box);
    map_layout->setContentsMargins(0, 0, 0, 0);
    map_layout->addWidget(map_toolbar_);
    map_layout->addWidget(route_bar_);  // hidden until a route waits for its confirmation
    map_layout->addWidget(map_, 1);
    auto* state_box = new QWidget(this);
    auto* state_column = new QVBoxLayout(state_box);
    state_column->setContentsMargins(0, 0, 0, 0);
    state_column->addWidget(indicator_);
    state_column->addWidget(control_panel_);
    state_column->addWidget(telemetry_);
    state_column->addStretch(1);
    state_box->setMaximumWidth(420);
    upper_ = new QSplitter(Qt::Horizontal, this);
    upper_->setObjectName(QStringLiteral("upperSplitter"));
    upper_->addWidget(instruments);
    upper_->addWidget(map_box);
    upper_->addWidget(state_box);
    upper_->setStretchFactor(0, 2);
    upper_->setStretchFactor(1, 3);
    upper_->setStretchFactor(2, 0);

    lower_ = new QSplitter(Qt::Horizontal, this);
    lower_->addWidget(log_);
    lower_->addWidget(console_);
    lower_->setObjectName(QStringLiteral("lowerSplitter"));
    vertical_ = new QSplitter(Qt::Vertical, this);
    vertical_->addWidget(upper_);
    vertical_->addWidget(lower_);
    vertical_->setObjectName(QStringLiteral("verticalSplitter"));
    setCentralWidget(vertical_);

    // Devices: a dock of its own (an engineer's page, not a flight instrument), hidden at start
    // and not restored, so no STATUS is polled unless someone opens it.
    devices_ = new widgets::DevicesView(this);
    devices_dock_ = new QDockWidget(this);
    devices_dock_->setObjectName(QStringLiteral("devicesDock"));
    devices_dock_->setWidget(devices_);
    addDockWidget(Qt::BottomDockWidgetArea, devices_dock_);
    devices_dock_->hide();

    status_label_ = new QLabel(this);
    statusBar()->addPermanentWidget(status_label_);
    buildMenus();
    // The inspector's 3D view: a window of its own, fed from the link like the map. Not a child:
    // a QOpenGLWidget under this window would switch its whole backing store to OpenGL (which
    // Qt's offscreen platform cannot do). Deleted with this window; never keeps the app running.
    auto* inspector = new InspectorWindow(link_);
    inspector_ = inspector;
    inspector->setAttribute(Qt::WA_QuitOnClose, false);
    connect(this, &QObject::destroyed, inspector, [inspector] { delete inspector; });
    menuBar()->insertMenu(help_menu_->menuAction(), inspector->menu());
    // Map clicks are planned (route_planner_feed.h); the route shows on the map and in 3D.
    routes_ =
        new RoutePlannerFeed(link_, *sender_, *map_, *route_bar_, std::chrono::seconds(5), this);
    connect(routes_, &RoutePlannerFeed::routeChanged, inspector->view(),
            &widgets::CloudView::setRoute);
    connect(routes_, &RoutePlannerFeed::notice, this, [this](const QString& text) {
        statusBar()->showMessage(text, 10000);
        report(rllc::Level::Info, text);
    });
    flight_logs_ = new FlightLogMenu(this, &link_);
    menuBar()->insertMenu(help_menu_->menuAction(), flight_logs_->menu());
    connect(flight_logs_, &FlightLogMenu::done, this, [this](bool ok, const QString& text) {
        report(ok ? rllc::Level::Info : rllc::Level::Error, text);
    });

    // Before the console's connections: the feed classifies each line before the console asks
    // whether it was the feed's own once-a-second exchange (device_feed.h).
    device_feed_ = new DeviceFeed(link_, *sender_, devices_->model(), {}, this);
    connect(devices_dock_, &QDockWidget::visibilityChanged, device_feed_, &DeviceFeed::setActive);

    using widgets::RllcConsole;
    connect(&link_, &Link::lineReceived, this, [this](const QString& line) {
        if (device_feed_->isOwnTraffic(line)) return;
        console_->appendLine(RllcConsole::Direction::Rx, line, link_.lineTime());
    });
    connect(&link_, &Link::lineSent, this, [this](const QString& line) {
        if (device_feed_->isOwnTraffic(line)) return;
        console_->appendLine(RllcConsole::Direction::Tx, line);
    });
    connect(&link_, &Link::statusChanged, this, &MainWindow::onStatus);
    connect(&link_, &Link::telemetryReceived, this, &MainWindow::onTelemetry);
    // A replayed message is shown at the time it was recorded (Link::lineTime).
    connect(&link_, &Link::messageReceived, this,
            [this](rllc::Level level, const QString& source, const QString& text) {
                addLog(level, source, text, link_.lineTime());
            });
    connect(lights_, &widgets::WarningLights::lightClicked, log_,
            &widgets::MessageLogView::showLevel);
    connect(map_, &widgets::MapView::waypointRequested, controls_, &StationControls::goToPoint);
    connect(controls_, &StationControls::routeRequested, this,
            [this](double x, double y, double z) {
                if (!replay_) routes_->planTo(x, y, z);  // PLAN: nothing to plan with on a replay
            });
    connect(map_, &widgets::MapView::waypointRefused, this, [this](const QString& reason) {
        statusBar()->showMessage(reason, 10000);
        report(rllc::Level::Warning, reason);
    });
    connect(height_, &widgets::HeightSlider::targetHeightRequested, this,
            &MainWindow::onHeightRequested);
    connect(&link_, &Link::problem, this,
            [this](const QString& text) { report(rllc::Level::Warning, text); });
    connect(console_, &RllcConsole::commandEntered, this, &MainWindow::onCommand);

    // Every vehicle command goes through command(): a replay sends none (its controls are off).
    connect(controls_, &StationControls::command, this, &MainWindow::command);
    connect(seat_, &PilotSeatControls::command, this, &MainWindow::command);
    connect(seat_, &PilotSeatControls::notice, this,
            [this](const QString& text) { report(rllc::Level::Warning, text); });
    connect(&link_, &Link::statusChanged, seat_, &PilotSeatControls::setStatus);
    connect(controls_, &StationControls::notice, this,
            [this](const QString& text) { statusBar()->showMessage(text, 5000); });
    connect(controls_, &StationControls::velocityModeChanged, pilot_,
            &GamepadPilot::setVelocityMode);
    connect(pilot_, &GamepadPilot::command, this, &MainWindow::command);
    connect(sender_, &CommandSender::refused, this, &MainWindow::onRefused);
    map_feed_ = new MapFeed(link_, *sender_, *map_, this);
    connect(sender_, &CommandSender::notSent, this, &MainWindow::onNotSent);
    connect(sender_, &CommandSender::noReply, this, [this](const QString& command) {
        if (device_feed_->isOwnTraffic(command)) return;  // the Devices panel's background poll
        report(rllc::Level::Warning, QStringLiteral("RLLC"),
               tr("%1: no reply (the connection ended)").arg(command));
    });
    connect(log_, &widgets::MessageLogView::filtersChanged, this, [this] {
        QSettings().setValue(QStringLiteral("messages/filters"), log_->saveState());
    });

    if (options.gamepad) connectGamepad();

    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    vertical_->restoreState(settings.value(QStringLiteral("window/vertical")).toByteArray());
    lower_->restoreState(settings.value(QStringLiteral("window/lower")).toByteArray());
    if (!upper_->restoreState(settings.value(QStringLiteral("window/upper")).toByteArray())) {
        // First start: instruments and map get the room, the button column what it needs.
        upper_->setSizes({460, 620, 340});
    }
    log_->restoreState(settings.value(QStringLiteral("messages/filters")).toMap());
    if (settings.value(QStringLiteral("window/geometry")).isNull()) resize(1200, 800);
    const QString language =
        settings.value(QStringLiteral("ui/language"), QStringLiteral("en")).toString();
    if (!translations_->setLanguage(language)) translations_->setLanguage(QStringLiteral("en"));
    retranslateUi();
    onStatus(link_.status());
}

MainWindow::~MainWindow() = default;

void MainWindow::connectGamepad() {
    GamepadConfig config;
    config.shaping = loadShaping();
    gamepad_ = std::make_unique<Gamepad>(config);
    if (!gamepad_->available()) {
        report(rllc::Level::Warning, QStringLiteral("Gamepad"),
               tr("game controllers unavailable: %1").arg(gamepad_->initError()));
        return;
    }
    connect(gamepad_.get(), &Gamepad::sticksChanged, pilot_, &GamepadPilot::setSticks);
    connect(gamepad_.get(), &Gamepad::attached, this, [this](const QString& name) {
        report(rllc::Level::Info, QStringLiteral("Gamepad"), tr("%1 connected").arg(name));
    });
    connect(gamepad_.get(), &Gamepad::detached, this, [this](const QString& name) {
        pilot_->detached();  // HOLD once
        report(rllc::Level::Warning, QStringLiteral("Gamepad"),
               tr("%1 disconnected: HOLD sent, the vehicle holds its position").arg(name));
    });
    connect(gamepad_.get(), &Gamepad::action, this, [this](GamepadAction a) {
        // Through the same actions as buttons and keys.
        switch (a) {
            case GamepadAction::TakeOff:
                controls_->action(StationControls::TakeOff)->trigger();
                break;
            case GamepadAction::Land:
                controls_->action(StationControls::Land)->trigger();
                break;
            case GamepadAction::Hold:
                controls_->action(StationControls::Hold)->trigger();
                break;
            case GamepadAction::ToggleVelocityMode:
                controls_->action(StationControls::VelocityMode)->toggle();
                break;
            case GamepadAction::RotateLeft:
                controls_->action(StationControls::RotateLeft)->trigger();
                break;
            case GamepadAction::RotateRight:
                controls_->action(StationControls::RotateRight)->trigger();
                break;
            case GamepadAction::HeightUp:
                controls_->action(StationControls::HeightUp)->trigger();
                break;
            case GamepadAction::HeightDown:
                controls_->action(StationControls::HeightDown)->trigger();
                break;
        }
    });
    // The chord (LB + RB + Start held 1 s) is the pad's guard; it stops at once.
    connect(gamepad_.get(), &Gamepad::estopChord, this, [this] {
        if (replay_) return;  // no vehicle
        report(rllc::Level::Info, QStringLiteral("Gamepad"),
               tr("emergency stop chord held: sending ESTOP CONFIRM"));
        command(commands::estop());
    });
}

void MainWindow::buildMenus() {
    connection_menu_ = menuBar()->addMenu(QString());
    connect_action_ = connection_menu_->addAction(QString(), this, &MainWindow::connectDialog);
    disconnect_action_ = connection_menu_->addAction(QString(), this, [this] { link_.close(); });
    connection_menu_->addSeparator();
    quit_action_ =
        connection_menu_->addAction(QString(), QKeySequence::Quit, this, &QWidget::close);

    vehicle_menu_ = menuBar()->addMenu(QString());
    for (int i = 0; i < StationControls::ActionCount; ++i) {
        if (i == StationControls::VelocityMode || i == StationControls::EmergencyStop)
            vehicle_menu_->addSeparator();
        vehicle_menu_->addAction(controls_->action(static_cast<StationControls::Id>(i)));
    }
    vehicle_menu_->addSeparator();
    for (int i = 0; i < PilotSeatControls::ActionCount; ++i)
        vehicle_menu_->addAction(seat_->action(static_cast<PilotSeatControls::Id>(i)));

    view_menu_ = menuBar()->addMenu(QString());
    view_menu_->addAction(devices_dock_->toggleViewAction());

    settings_menu_ = menuBar()->addMenu(QString());
    gamepad_settings_action_ =
        settings_menu_->addAction(QString(), this, &MainWindow::gamepadSettings);

    language_menu_ = menuBar()->addMenu(QString());
    language_group_ = new QActionGroup(this);
    for (const QString& code : Translations::available()) {
        QAction* a = language_menu_->addAction(Translations::nativeName(code));
        a->setCheckable(true);
        a->setData(code);
        language_group_->addAction(a);
        connect(a, &QAction::triggered, this, [this, code] { setLanguage(code); });
    }

    help_menu_ = menuBar()->addMenu(QString());
    shortcuts_action_ = help_menu_->addAction(QString(), this, [this] {
        ShortcutsDialog dialog(this, this);
        dialog.exec();
    });
    shortcuts_action_->setShortcut(QKeySequence::HelpContents);
    gamepad_help_action_ = help_menu_->addAction(QString(), this, [this] {
        GamepadHelpDialog dialog(this);
        dialog.exec();
    });
    about_action_ = help_menu_->addAction(QString(), this, [this] {
        QMessageBox::about(this, tr("About Kestrel station"),
                           tr("Kestrel ground station %1: talks RLLC to kestrel-onboard.")
                               .arg(QCoreApplication::applicationVersion()));
    });
}

void MainWindow::retranslateUi() {
    connection_menu_->setTitle(tr("&Connection"));
    connect_action_->setText(tr("&Connect…"));
    disconnect_action_->setText(tr("&Disconnect"));
    quit_action_->setText(tr("&Quit"));
    vehicle_menu_->setTitle(tr("&Vehicle"));
    view_menu_->setTitle(tr("V&iew"));
    devices_dock_->setWindowTitle(tr("Devices"));  // also the View menu's entry
    settings_menu_->setTitle(tr("&Settings"));
    gamepad_settings_action_->setText(tr("&Gamepad…"));
    language_menu_->setTitle(tr("&Language"));
    help_menu_->setTitle(tr("&Help"));
    shortcuts_action_->setText(tr("&Keyboard shortcuts…"));
    gamepad_help_action_->setText(tr("&Gamepad layout…"));
    about_action_->setText(tr("&About…"));
    for (QAction* a : language_group_->actions())
        a->setChecked(a->data().toString() == translations_->language());
    controls_->retranslateUi();
    seat_->retranslateUi();
    routes_->retranslateUi();
    if (flight_logs_) flight_logs_->retranslateUi();
    // Instruments that draw their texts while painting show the new language on the next paint.
    horizon_->update();
    lights_->update();
    map_->update();
    status_label_->setText(indicator_->text());
    retranslateReplay();
    updateTitle();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QMainWindow::changeEvent(event);
}

bool MainWindow::setLanguage(const QString& code) {
    QString error;
    if (!translations_->setLanguage(code, &error)) {
        report(rllc::Level::Warning, error);
        return false;
    }
    QSettings().setValue(QStringLiteral("ui/language"), code);
    retranslateUi();  // also when the language did not change (menu ticks)
    return true;
}

void MainWindow::report(rllc::Level level, const QString& text) {
    report(level, QStringLiteral("Station"), text);
}

void MainWindow::report(rllc::Level level, const QString& source, const QString& text) {
    addLog(level, source, text, QDateTime::currentDateTime());
}

void MainWindow::addLog(rllc::Level level, const QString& source, const QString& text,
                        const QDateTime& time) {
    log_->addMessage(toWidget(level), source, text, time);
    lights_->report(toWidget(level));  // Info lights nothing
}

void MainWindow::onStatus(const LinkStatus& status) {
    QString detail;
    if (status.state == LinkStatus::State::Connected && status.role) {
        detail = roleName(*status.role);
    } else if (status.state == LinkStatus::State::Reconnecting ||
               status.state == LinkStatus::State::Failed) {
        detail = status.reason;
    }
    setReplayMode(status.replaying());
    if (status.replaying()) {
        // Whose view it is, not a role: no vehicle takes orders from this window.
        indicator_->setState(widgets::ConnectionIndicator::State::Replay, status.replay);
    } else {
        indicator_->setState(toWidget(status.state), detail, status.retry_in_ms);
    }
    status_label_->setText(indicator_->text());
    if (status.state == LinkStatus::State::Connected) {
        role_ = status.role;
    } else {
        role_.reset();
        if (status.state != LinkStatus::State::Authenticating) {
            telemetry_->clear();
            controls_->clearTelemetry();
            last_tel_.reset();
        }
    }
    if (status.state == LinkStatus::State::Reconnecting ||
        status.state == LinkStatus::State::Failed) {
        report(status.auth_failed ? rllc::Level::Error : rllc::Level::Warning,
               tr("%1: %2").arg(describe(status.state), status.reason));
    }
    last_status_ = status;
    updateTitle();
}

void MainWindow::onTelemetry(const rllc::Telemetry& tel) {
    last_tel_ = tel;
    telemetry_->setTelemetry(tel);
    controls_->setTelemetry(tel);
    const HorizonAttitude a = horizonAttitude(tel);
    horizon_->setAttitude(a.roll_deg, a.pitch_deg, a.yaw_deg);
    height_->setHeight(tel.z);
    height_->setTarget(tel.tz);
    map_->setVehiclePose(tel.x, tel.y, tel.yaw * std::numbers::pi / 180.0);
    map_->setTarget(QPointF(tel.tx, tel.ty));
    const auto sx = tel.extra.number("sx"), sy = tel.extra.number("sy");
    map_->setSetpoint(sx && sy ? std::optional<QPointF>(QPointF(*sx, *sy)) : std::nullopt);
    // PieEye: its slices while it is active, what it cannot see, and its answer.
    const PieEyeTelemetry pie = pieEyeTelemetry(tel);
    map_->setPieEye(pie.levels);
    map_->setPieEyeSources(pie.sources);
    map_->setPieEyeAction(pie.action, pie.push_rad);
}

void MainWindow::onHeightRequested(double h_m) {
    if (!last_tel_ || last_tel_->mode == "landed") {
        // On the ground a target height is the next take-off's height.
        controls_->setTakeoffHeight(h_m);
        statusBar()->showMessage(
            tr("Take-off height %1 m: press Take off").arg(commands::number(h_m, 2)), 10000);
        return;
    }
    controls_->goToHeight(h_m);
}

void MainWindow::onRefused(const QString& command, const QString& code, const QString& reason) {
    // A daemon without PLAN: the planner flies the straight line instead and says so (notice).
    if (RoutePlannerFeed::isOldDaemonRefusal(command, code)) return;
    const QString key = verbOf(command) + QLatin1Char(' ') + code + QLatin1Char(' ') + reason;
    const bool repeat = key == last_refusal_ && refusal_clock_.isValid() &&
                        refusal_clock_.elapsed() < kRefusalRepeatMs;
    refusal_clock_.start();
    if (repeat) {
        ++refusal_repeats_;
        statusBar()->showMessage(
            tr("%1 refused (%2): %3 — %n time(s) more", nullptr, refusal_repeats_)
                .arg(verbOf(command), code, reason),
            10000);
        return;
    }
    last_refusal_ = key;
    refusal_repeats_ = 0;
    const QString text = tr("%1 refused (%2): %3").arg(command, code, reason);
    statusBar()->showMessage(text, 10000);
    report(code == QLatin1String("internal") ? rllc::Level::Error : rllc::Level::Warning,
           QStringLiteral("RLLC"), text);
}

void MainWindow::onNotSent(const QString& command, const QString& reason) {
    const QString text = tr("%1 not sent: %2").arg(command, reason);
    statusBar()->showMessage(text, 10000);
    console_->appendLine(widgets::RllcConsole::Direction::Local, text);
    report(rllc::Level::Warning, QStringLiteral("RLLC"), text);
}

void MainWindow::updateTitle() {
    if (last_status_.replaying()) {
        setWindowTitle(tr("Kestrel station — replay of %1").arg(last_status_.replay));
        return;
    }
    setWindowTitle(role_ ? tr("Kestrel station — %1").arg(roleName(*role_))
                         : tr("Kestrel station — not connected"));
}

void MainWindow::onCommand(const QString& line) {
    command(line);
}

void MainWindow::command(const QString& line) {
    if (replay_) return;  // the controls are off; a queued signal may still arrive
    sender_->send(line);
}

void MainWindow::setReplayMode(bool on) {
    if (on == replay_) return;
    replay_ = on;
    // Every way to command the vehicle: buttons, keys and gamepad actions (one QAction each),
    // the pilot seat (PilotSeatControls follows the status), map clicks, the height slider's
    // input, the console's command line, connecting elsewhere.
    for (int i = 0; i < StationControls::ActionCount; ++i)
        controls_->action(static_cast<StationControls::Id>(i))->setEnabled(!on);
    map_->setWaypointsEnabled(!on);
    height_->spinBox()->setEnabled(!on);
    height_->confirmButton()->setEnabled(!on);
    height_->scale()->setEnabled(!on);
    console_->commandLine()->setEnabled(!on);
    connect_action_->setEnabled(!on);
    disconnect_action_->setEnabled(!on);
    retranslateReplay();
}

void MainWindow::retranslateReplay() {
    console_->commandLine()->setPlaceholderText(replay_ ? tr("Replay: nothing is sent to a vehicle")
                                                        : QString());
}

void MainWindow::gamepadSettings() {
    const StickShapingConfig current = gamepad_ ? gamepad_->config().shaping : loadShaping();
    QString state = tr("none connected");
    if (!gamepad_ || !gamepad_->available()) {
        state = tr("unavailable");
    } else if (gamepad_->connected()) {
        state = gamepad_->name();
    }
    GamepadSettingsDialog dialog(current, state, this);
    if (dialog.exec() != QDialog::Accepted) return;
    const StickShapingConfig shaping = dialog.shaping();
    if (gamepad_) gamepad_->setShaping(shaping);
    saveShaping(shaping);
}

void MainWindow::connectDialog() {
    QSettings settings;
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Connect to kestrel-onboard"));
    auto* address = new QLineEdit(
        settings.value(QStringLiteral("connect/address"), QStringLiteral("127.0.0.1:1300"))
            .toString(),
        &dialog);
    auto* key =
        new QLineEdit(settings.value(QStringLiteral("connect/keyFile")).toString(), &dialog);
    auto* browse = new QPushButton(tr("Browse…"), &dialog);
    connect(browse, &QPushButton::clicked, &dialog, [&] {
        const QString f = QFileDialog::getOpenFileName(&dialog, tr("RLLC key file"), key->text());
        if (!f.isEmpty()) key->setText(f);
    });
    auto* key_row = new QHBoxLayout;
    key_row->addWidget(key, 1);
    key_row->addWidget(browse);
    // TLS (SECURITY.md): the daemon's certificate is pinned by its SHA-256 fingerprint. Left
    // empty, the first attempt fails and shows the fingerprint the daemon presented.
    auto* tls = new QCheckBox(tr("TLS (kestrel-onboard --tls)"), &dialog);
    tls->setChecked(settings.value(QStringLiteral("connect/tls"), false).toBool());
    auto* fingerprint =
        new QLineEdit(settings.value(QStringLiteral("connect/tlsFingerprint")).toString(), &dialog);
    fingerprint->setPlaceholderText(tr("SHA-256 from the daemon's log: AB:CD:…"));
    fingerprint->setEnabled(tls->isChecked());
    connect(tls, &QCheckBox::toggled, fingerprint, &QLineEdit::setEnabled);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* form = new QFormLayout(&dialog);
    form->addRow(tr("Address (host:port)"), address);
    form->addRow(tr("Key file"), key_row);
    form->addRow(QString(), tls);
    form->addRow(tr("Certificate fingerprint"), fingerprint);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted) return;

    QString error;
    const auto hp = parseHostPort(address->text().trimmed(), &error);
    if (!hp) {
        QMessageBox::warning(this, tr("Connect"), error);
        return;
    }
    const rllc::KeyFileResult k = rllc::loadKeyFile(key->text().toStdString(), false);
    if (!k.ok) {
        QMessageBox::warning(this, tr("Connect"), QString::fromStdString(k.error));
        return;
    }
    settings.setValue(QStringLiteral("connect/address"), address->text().trimmed());
    const QString pin = fingerprint->text().trimmed();
    if (tls->isChecked() && !pin.isEmpty() && parseFingerprint(pin).isEmpty()) {
        QMessageBox::warning(this, tr("Connect"),
                             tr("The certificate fingerprint must be 64 hex digits (pairs may "
                                "be separated by ':')."));
        return;
    }
    settings.setValue(QStringLiteral("connect/keyFile"), key->text());
    settings.setValue(QStringLiteral("connect/tls"), tls->isChecked());
    settings.setValue(QStringLiteral("connect/tlsFingerprint"), pin);
    link_.open(Endpoint{hp->host, hp->port, QString::fromStdString(k.key), tls->isChecked(), pin});
}

void MainWindow::saveSettings() const {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/vertical"), vertical_->saveState());
    settings.setValue(QStringLiteral("window/lower"), lower_->saveState());
    settings.setValue(QStringLiteral("window/upper"), upper_->saveState());
    settings.setValue(QStringLiteral("messages/filters"), log_->saveState());
    settings.setValue(QStringLiteral("ui/language"), translations_->language());
    if (gamepad_) saveShaping(gamepad_->config().shaping);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveSettings();
    event->accept();
}

}  // namespace kestrel::station
