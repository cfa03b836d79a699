<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>Disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Authenticating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconnecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>StickShaping</name>
    <message>
        <source>deadzone %1 is outside 0..0.5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expo %1 is outside 0..1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::CommandSender</name>
    <message>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::Gamepad</name>
    <message>
        <source>game controller</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadHelpDialog</name>
    <message>
        <source>Gamepad layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Function</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity control: the sticks stream VEL at 25 Hz while deflected; centred, the vehicle holds (HOLD is sent once). Position control: the sticks are ignored. Unplugging the pad sends HOLD and raises a warning. Deadzone and expo: Settings → Gamepad.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadLayoutPicture</name>
    <message>
        <source>Left stick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forward/back, left/right (velocity)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right stick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>climb/descend, yaw left/right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>land</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>switch velocity/position control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D-pad ◀ ▶</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rotate 90° left/right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D-pad ▲ ▼</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height ±0.25 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LB + RB + Start (1 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadSettingsDialog</name>
    <message>
        <source>Gamepad settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deflection (fraction of full travel) that still counts as centred</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0 = linear, 1 = cubic: finer control near the centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deadzone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expo</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::MainWindow</name>
    <message>
        <source>%1: no reply (the connection ended)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>game controllers unavailable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 disconnected: HOLD sent, the vehicle holds its position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stop chord</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Kestrel station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kestrel ground station %1: talks RLLC to kestrel-onboard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Connection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Connect…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Gamepad…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Gamepad layout…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 refused (%2): %3 — %n time(s) more</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1 refused (%2): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 not sent: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kestrel station — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kestrel station — not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unavailable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect to kestrel-onboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLLC key file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Address (host:port)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Key file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::ShortcutsDialog</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Letter keys act when the RLLC command line does not have the focus. The emergency stop needs two presses of F12 within 3 s.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::SimProcess</name>
    <message>
        <source>kestrel-onboard did not report &apos;listening&apos; within %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot start %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no kestrel-onboard executable at %1 (use --onboard PATH)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create a temporary directory for the key: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write the key file: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kestrel-onboard announced an unusable address: &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kestrel-onboard crashed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kestrel-onboard exited with code %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1; its stderr ends with:
%2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::SmokeTest</name>
    <message>
        <source>no TEL within %1 s (link: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>smoke-test: ok (first TEL after %1 ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>login refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>smoke-test: failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::Station</name>
    <message>
        <source>kestrel-onboard listens on %1:%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulator: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>starting %1 --sim %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::StationControls</name>
    <message numerus="yes">
        <source>Emergency stop armed: press again within %n s to stop the motors</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Emergency stop disarmed (not confirmed in time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Land</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate left 90°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate right 90°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height +0.25 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height −0.25 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CONFIRM emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take off to the height slider&apos;s target (1.0 m if none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Descend and land where the vehicle is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop and hold the current position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn 90° anticlockwise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn 90° clockwise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raise the target by 0.25 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower the target by 0.25 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On: the gamepad&apos;s sticks fly the vehicle by velocity. Off: position control, sticks ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motors off now. Press twice within 3 s: the first press arms, the second confirms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No telemetry yet: the current target height is unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No telemetry yet: the target height cannot be set</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::TcpLink</name>
    <message>
        <source>no login within %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a line from the server was longer than %1 bytes and was dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>malformed line from the server during login: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>malformed line from the server: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bad TEL: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bad MSG: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connection lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the server closed the connection during login</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::TelemetryPanel</name>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position x y z [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Roll pitch yaw [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target x y z [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Battery [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TEL rate [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::station::Translations</name>
    <message>
        <source>unknown language &apos;%1&apos; (available: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the translation %1 is missing</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::ArtificialHorizon</name>
    <message>
        <source>Artificial horizon: roll, pitch and heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::ConnectionIndicator</name>
    <message>
        <source>Disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Authenticating…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected as %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connection lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 — reconnecting in %n s</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::HeightSlider</name>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New target height; Enter confirms, Esc cancels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send the proposed target height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MapToolbar</name>
    <message>
        <source>Rotate North Up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On: world +x points up. Off: the vehicle&apos;s heading points up.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disp. Trails</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the breadcrumb trail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disp. Heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the heading line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disp. Position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the vehicle&apos;s coordinates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the vehicle in the centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag (or click twice) to measure a distance; Shift does the same in any mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>+</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>−</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom out</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MapView</name>
    <message>
        <source>Go here? (x %1 m, y %2 m) — Enter/click again to confirm, Esc to cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(%1, %2) m is outside the geofence x %3…%4 m, y %5…%6 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1 m, y %2 m, ψ %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MessageLogModel</name>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Message</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MessageLogView</name>
    <message>
        <source>General</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fatals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Safety</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Server</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Broadcaster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLLC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Info</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fatal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All sources</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show only this source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <extracomment>A message-log tab: its name and how many messages it holds.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Info %1 · Warning %2 · Error %3 · Fatal %4 — showing %5 of %6</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::RllcConsole</name>
    <message>
        <source>Copy all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the newest line in view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show TEL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the telemetry lines (25 Hz)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLLC command, e.g. PING</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n TEL line(s) hidden</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::WarningLights</name>
    <message>
        <source>Click a light to show its messages and acknowledge it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fatal (%1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>options</name>
    <message>
        <source>&apos;%1&apos; is not HOST:PORT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no port in 1..65535</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kestrel ground station: talks RLLC to kestrel-onboard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect to a running kestrel-onboard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The RLLC key file (with --connect).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start kestrel-onboard --sim as a child on a free loopback port with a fresh key and connect to it. Optional argument: the scenario (default arena), e.g. --sim=arena or --sim arena.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The kestrel-onboard binary for --sim (default: next to this program).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect, wait for the first TEL (20 s at most), print the result and exit: 0 on success, 1 with the reason.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User interface language: en, de or fr (default: the last one chosen in the Language menu, else en).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--lang: unknown language &apos;%1&apos; (available: en, de, fr)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--sim and --connect exclude each other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--connect needs --key-file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--smoke-test needs --sim or --connect</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
