<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Verbinde</translation>
    </message>
    <message>
        <source>Authenticating</source>
        <translation>Anmeldung</translation>
    </message>
    <message>
        <source>Connected</source>
        <translation>Verbunden</translation>
    </message>
    <message>
        <source>Reconnecting</source>
        <translation>Neuverbindung</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>StickShaping</name>
    <message>
        <source>deadzone %1 is outside 0..0.5</source>
        <translation>Totzone %1 liegt außerhalb von 0..0,5</translation>
    </message>
    <message>
        <source>expo %1 is outside 0..1</source>
        <translation>Expo %1 liegt außerhalb von 0..1</translation>
    </message>
</context>
<context>
    <name>kestrel::station::CommandSender</name>
    <message>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
</context>
<context>
    <name>kestrel::station::CompareWindow</name>
    <message>
        <source>The comparison failed: %1</source>
        <translation>Der Vergleich ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Comparison cancelled; nothing changed.</source>
        <translation>Vergleich abgebrochen; nichts wurde geändert.</translation>
    </message>
    <message>
        <source>Kestrel inspector — compare inspections</source>
        <translation>Kestrel-Inspektor — Inspektionen vergleichen</translation>
    </message>
    <message>
        <source>Reference (A):</source>
        <translation>Referenz (A):</translation>
    </message>
    <message>
        <source>New (B):</source>
        <translation>Neu (B):</translation>
    </message>
    <message>
        <source>Initial alignment:</source>
        <translation>Anfangsausrichtung:</translation>
    </message>
    <message>
        <source>Shift B by x, y, z:</source>
        <translation>B verschieben um x, y, z:</translation>
    </message>
    <message>
        <source>Turn B about z by:</source>
        <translation>B um z drehen um:</translation>
    </message>
    <message>
        <source>Change threshold:</source>
        <translation>Änderungsschwelle:</translation>
    </message>
    <message>
        <source>Alignment (B onto A):</source>
        <translation>Ausrichtung (B auf A):</translation>
    </message>
    <message>
        <source>Changes:</source>
        <translation>Änderungen:</translation>
    </message>
    <message>
        <source>Manual: in the view, the arrow keys shift B along the screen, Page Up / Down raise or lower it, [ and ] turn it (Shift: ×10).</source>
        <translation>Manuell: In der Ansicht verschieben die Pfeiltasten B entlang des Bildschirms, Bild auf / ab heben oder senken es, [ und ] drehen es (Umschalt: ×10).</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <source>Manual (then ICP)</source>
        <translation>Manuell (dann ICP)</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Export differences…</source>
        <translation>Unterschiede exportieren…</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Centre x (m)</source>
        <translation>Mitte x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <source>z (m)</source>
        <translation>z (m)</translation>
    </message>
    <message>
        <source>Size x (m)</source>
        <translation>Größe x (m)</translation>
    </message>
    <message>
        <source>Moved</source>
        <translation>Verschoben</translation>
    </message>
    <message>
        <source>translation (%1, %2, %3) m, yaw %4°; ICP fitness %5 m² (RMS %6 cm)%7</source>
        <translation>Verschiebung (%1, %2, %3) m, Gier %4°; ICP-Güte %5 m² (RMS %6 cm)%7</translation>
    </message>
    <message>
        <source> — ICP did not converge</source>
        <translation> — ICP ist nicht konvergiert</translation>
    </message>
    <message>
        <source>appeared</source>
        <translation>hinzugekommen</translation>
    </message>
    <message>
        <source>disappeared</source>
        <translation>verschwunden</translation>
    </message>
    <message>
        <source>to #%1, %2 m</source>
        <translation>nach #%1, %2 m</translation>
    </message>
    <message>
        <source>from #%1</source>
        <translation>von #%1</translation>
    </message>
    <message>
        <source>not run yet</source>
        <translation>noch nicht ausgeführt</translation>
    </message>
    <message>
        <source>Reading the clouds</source>
        <translation>Wolken werden gelesen</translation>
    </message>
    <message>
        <source>Initial alignment</source>
        <translation>Anfangsausrichtung</translation>
    </message>
    <message>
        <source>ICP</source>
        <translation>ICP</translation>
    </message>
    <message>
        <source>Change detection</source>
        <translation>Änderungserkennung</translation>
    </message>
    <message>
        <source>Clustering</source>
        <translation>Clusterbildung</translation>
    </message>
    <message>
        <source>Writing the differences</source>
        <translation>Unterschiede werden geschrieben</translation>
    </message>
    <message>
        <source>Starting</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Reference A: %1 points.</source>
        <translation>Referenz A: %1 Punkte.</translation>
    </message>
    <message>
        <source>New B: %1 points.</source>
        <translation>Neu B: %1 Punkte.</translation>
    </message>
    <message>
        <source>Reference cloud (A)</source>
        <translation>Referenzwolke (A)</translation>
    </message>
    <message>
        <source>New cloud (B)</source>
        <translation>Neue Wolke (B)</translation>
    </message>
    <message>
        <source>Compare inspections</source>
        <translation>Inspektionen vergleichen</translation>
    </message>
    <message>
        <source>A comparison is already running.</source>
        <translation>Ein Vergleich läuft bereits.</translation>
    </message>
    <message>
        <source>Load the reference cloud (A) and the new cloud (B) first.</source>
        <translation>Zuerst die Referenzwolke (A) und die neue Wolke (B) laden.</translation>
    </message>
    <message>
        <source>cannot create a temporary directory: %1</source>
        <translation>kann kein temporäres Verzeichnis anlegen: %1</translation>
    </message>
    <message>
        <source>Comparing…</source>
        <translation>Vergleiche…</translation>
    </message>
    <message>
        <source>The comparison&apos;s result cannot be read: %1</source>
        <translation>Das Ergebnis des Vergleichs ist nicht lesbar: %1</translation>
    </message>
    <message>
        <source>The comparison&apos;s result cannot be read: its files hold %1 + %2 points, its summary %3 + %4</source>
        <translation>Das Ergebnis des Vergleichs ist nicht lesbar: seine Dateien enthalten %1 + %2 Punkte, seine Zusammenfassung %3 + %4</translation>
    </message>
    <message>
        <source>%1 change clusters, %2 of them a moved object; %3 points appeared, %4 disappeared (threshold %5 m).</source>
        <translation>%1 Änderungscluster, davon %2 ein verschobenes Objekt; %3 Punkte hinzugekommen, %4 verschwunden (Schwelle %5 m).</translation>
    </message>
    <message>
        <source>No comparison result to export yet.</source>
        <translation>Noch kein Vergleichsergebnis zum Exportieren.</translation>
    </message>
    <message>
        <source>%1: the differences are written as .ply or .pcd</source>
        <translation>%1: die Unterschiede werden als .ply oder .pcd geschrieben</translation>
    </message>
    <message>
        <source>Export differences</source>
        <translation>Unterschiede exportieren</translation>
    </message>
    <message>
        <source>Labelled PLY (*.ply);;Labelled PCD (*.pcd)</source>
        <translation>Beschriftetes PLY (*.ply);;Beschriftetes PCD (*.pcd)</translation>
    </message>
    <message>
        <source>Exported %1 and %2.</source>
        <translation>%1 und %2 exportiert.</translation>
    </message>
    <message>
        <source>Changes</source>
        <translation>Änderungen</translation>
    </message>
    <message>
        <source>unchanged (A and aligned B)</source>
        <translation>unverändert (A und ausgerichtetes B)</translation>
    </message>
    <message>
        <source>appeared (in B only)</source>
        <translation>hinzugekommen (nur in B)</translation>
    </message>
    <message>
        <source>disappeared (in A only)</source>
        <translation>verschwunden (nur in A)</translation>
    </message>
    <message>
        <source>moved (both places)</source>
        <translation>verschoben (beide Orte)</translation>
    </message>
    <message>
        <source>selected cluster</source>
        <translation>ausgewählter Cluster</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Vorschau</translation>
    </message>
    <message>
        <source>reference A</source>
        <translation>Referenz A</translation>
    </message>
    <message>
        <source>new B, with the manual alignment applied (before the comparison)</source>
        <translation>neu B, mit der manuellen Ausrichtung (vor dem Vergleich)</translation>
    </message>
    <message>
        <source>#%1 moved to #%2</source>
        <translation>#%1 verschoben nach #%2</translation>
    </message>
    <message>
        <source>#%1 moved from #%2</source>
        <translation>#%1 verschoben von #%2</translation>
    </message>
    <message>
        <source>#%1 %2</source>
        <translation>#%1 %2</translation>
    </message>
    <message>
        <source>Loading reference A: %1…</source>
        <translation>Referenz A wird geladen: %1…</translation>
    </message>
    <message>
        <source>Loading new B: %1…</source>
        <translation>Neu B wird geladen: %1…</translation>
    </message>
    <message>
        <source>A cloud is still loading: wait for it.</source>
        <translation>Eine Punktwolke wird noch geladen: bitte warten.</translation>
    </message>
    <message>
        <source>Clouds and flight logs (*.ply *.pcd *.xyz *.csv *.kbb)</source>
        <translation>Punktwolken und Flugprotokolle (*.ply *.pcd *.xyz *.csv *.kbb)</translation>
    </message>
    <message>
        <source>Compare two flight logs or two clouds: the check of what each flight saw needs both flights&apos; beams.</source>
        <translation>Zwei Flugprotokolle oder zwei Punktwolken vergleichen: die Prüfung, was jeder Flug gesehen hat, braucht die Strahlen beider Flüge.</translation>
    </message>
    <message>
        <source>The comparison&apos;s result cannot be read: it says %1 points were seen by one flight only, its file holds %2</source>
        <translation>Das Ergebnis des Vergleichs ist nicht lesbar: es nennt %1 Punkte, die nur ein Flug gesehen hat, seine Datei enthält %2</translation>
    </message>
    <message>
        <source>%1 clusters (%2 points) seen by one flight only: not observed by the other, no change.</source>
        <translation>%1 Cluster (%2 Punkte) nur von einem Flug gesehen: vom anderen nicht beobachtet, keine Änderung.</translation>
    </message>
    <message>
        <source>not observed</source>
        <translation>nicht beobachtet</translation>
    </message>
    <message>
        <source>not observed (the other flight never looked there)</source>
        <translation>nicht beobachtet (der andere Flug hat nie dorthin geschaut)</translation>
    </message>
</context>
<context>
    <name>kestrel::station::DeviceFeed</name>
    <message>
        <source>the vehicle refused STATUS (%1: %2); not asked again until the next connection</source>
        <translation>das Fluggerät hat STATUS abgelehnt (%1: %2); bis zur nächsten Verbindung nicht erneut gefragt</translation>
    </message>
</context>
<context>
    <name>kestrel::station::DoseSourcesOverlay</name>
    <message>
        <source>%1 ± %2 µSv/h at 1 m</source>
        <translation>%1 ± %2 µSv/h in 1 m</translation>
    </message>
    <message>
        <source>%1 µSv/h at 1 m</source>
        <translation>%1 µSv/h in 1 m</translation>
    </message>
    <message>
        <source>source %1
%2</source>
        <translation>Quelle %1
%2</translation>
    </message>
    <message>
        <source>Radiation sources: locating…</source>
        <translation>Strahlungsquellen: werden lokalisiert…</translation>
    </message>
    <message>
        <source>Radiation sources: not estimated (%1)</source>
        <translation>Strahlungsquellen: nicht geschätzt (%1)</translation>
    </message>
    <message>
        <source>Radiation sources: not estimated (the tool&apos;s output: %1)</source>
        <translation>Strahlungsquellen: nicht geschätzt (Ausgabe des Werkzeugs: %1)</translation>
    </message>
    <message>
        <source>Radiation sources: none (the readings are the background, %1 µSv/h)</source>
        <translation>Strahlungsquellen: keine (die Messwerte sind der Untergrund, %1 µSv/h)</translation>
    </message>
    <message numerus="yes">
        <source>Radiation sources: %n found (model chosen by %1)</source>
        <translation>
            <numerusform>Strahlungsquellen: %n gefunden (Modell gewählt nach %1)</numerusform>
            <numerusform>Strahlungsquellen: %n gefunden (Modell gewählt nach %1)</numerusform>
        </translation>
    </message>
    <message>
        <source>(updating…)</source>
        <translation>(wird aktualisiert…)</translation>
    </message>
</context>
<context>
    <name>kestrel::station::FlightLogMenu</name>
    <message>
        <source>&amp;Flight logs</source>
        <translation>&amp;Flugprotokolle</translation>
    </message>
    <message>
        <source>Mission &amp;report from a log…</source>
        <translation>Missions&amp;bericht aus einem Protokoll…</translation>
    </message>
    <message>
        <source>Figures, PDF and the Table 7.1 summary of a black-box log (.kbb)</source>
        <translation>Grafiken, PDF und die Zusammenfassung nach Tabelle 7.1 eines Flugschreiber-Protokolls (.kbb)</translation>
    </message>
    <message>
        <source>mission report: %1</source>
        <translation>Missionsbericht: %1</translation>
    </message>
    <message>
        <source>mission report of %1 written to %2 (flight %3 s, RMSE from target %4 m)</source>
        <translation>Missionsbericht von %1 nach %2 geschrieben (Flug %3 s, RMSE zum Ziel %4 m)</translation>
    </message>
    <message>
        <source>Open a flight log</source>
        <translation>Flugprotokoll öffnen</translation>
    </message>
    <message>
        <source>Kestrel flight logs (*.kbb)</source>
        <translation>Kestrel-Flugprotokolle (*.kbb)</translation>
    </message>
    <message>
        <source>Folder for the report</source>
        <translation>Ordner für den Bericht</translation>
    </message>
    <message>
        <source>Mission report</source>
        <translation>Missionsbericht</translation>
    </message>
    <message>
        <source>The report is in %1. Open the folder?</source>
        <translation>Der Bericht liegt in %1. Ordner öffnen?</translation>
    </message>
    <message>
        <source>flight log downloaded and verified: %1</source>
        <translation>Flugprotokoll heruntergeladen und geprüft: %1</translation>
    </message>
    <message>
        <source>log download failed: %1</source>
        <translation>Herunterladen des Protokolls fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>log download: this window replays a log; there is no vehicle</source>
        <translation>Protokoll herunterladen: dieses Fenster spielt ein Protokoll ab; es gibt kein Fahrzeug</translation>
    </message>
    <message>
        <source>Replay a flight log</source>
        <translation>Flugprotokoll abspielen</translation>
    </message>
    <message>
        <source>replaying %1 in a new window</source>
        <translation>%1 wird in einem neuen Fenster abgespielt</translation>
    </message>
    <message>
        <source>could not start the replay window</source>
        <translation>das Wiedergabefenster konnte nicht gestartet werden</translation>
    </message>
    <message>
        <source>Re&amp;play a log…</source>
        <translation>Protokoll &amp;abspielen…</translation>
    </message>
    <message>
        <source>Play a flight log through the station&apos;s window</source>
        <translation>Ein Flugprotokoll im Fenster der Station abspielen</translation>
    </message>
    <message>
        <source>&amp;Download…</source>
        <translation>&amp;Herunterladen…</translation>
    </message>
    <message>
        <source>Choose the vehicle&apos;s black-box logs to fetch over RLLC (the last flight&apos;s is preselected; resumable, verified by SHA-256)</source>
        <translation>Die Black-Box-Protokolle des Fahrzeugs zum Abruf über RLLC wählen (das des letzten Flugs ist vorausgewählt; fortsetzbar, per SHA-256 geprüft)</translation>
    </message>
    <message>
        <source>mission report: another report is still being written</source>
        <translation>Missionsbericht: ein anderer Bericht wird noch geschrieben</translation>
    </message>
</context>
<context>
    <name>kestrel::station::Gamepad</name>
    <message>
        <source>game controller</source>
        <translation>Gamecontroller</translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadHelpDialog</name>
    <message>
        <source>Gamepad layout</source>
        <translation>Gamepad-Belegung</translation>
    </message>
    <message>
        <source>Control</source>
        <translation>Bedienelement</translation>
    </message>
    <message>
        <source>Function</source>
        <translation>Funktion</translation>
    </message>
    <message>
        <source>Velocity control: the sticks stream VEL at 25 Hz while deflected; centred, the vehicle holds (HOLD is sent once). Position control: the sticks are ignored. Unplugging the pad sends HOLD and raises a warning. Deadzone and expo: Settings → Gamepad.</source>
        <translation>Geschwindigkeitssteuerung: Solange ein Stick ausgelenkt ist, wird VEL mit 25 Hz gesendet; in der Mitte hält das Fahrzeug (HOLD wird einmal gesendet). Positionssteuerung: Die Sticks werden ignoriert. Abziehen des Gamepads sendet HOLD und meldet eine Warnung. Totzone und Expo: Einstellungen → Gamepad.</translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadLayoutPicture</name>
    <message>
        <source>Left stick</source>
        <translation>Linker Stick</translation>
    </message>
    <message>
        <source>forward/back, left/right (velocity)</source>
        <translation>vor/zurück, links/rechts (Geschwindigkeit)</translation>
    </message>
    <message>
        <source>Right stick</source>
        <translation>Rechter Stick</translation>
    </message>
    <message>
        <source>climb/descend, yaw left/right</source>
        <translation>steigen/sinken, gieren links/rechts</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>take off</source>
        <translation>starten</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>land</source>
        <translation>landen</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>Position halten</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>switch velocity/position control</source>
        <translation>Geschwindigkeits-/Positionssteuerung umschalten</translation>
    </message>
    <message>
        <source>D-pad ◀ ▶</source>
        <translation>Steuerkreuz ◀ ▶</translation>
    </message>
    <message>
        <source>rotate 90° left/right</source>
        <translation>90° nach links/rechts drehen</translation>
    </message>
    <message>
        <source>D-pad ▲ ▼</source>
        <translation>Steuerkreuz ▲ ▼</translation>
    </message>
    <message>
        <source>height ±0.25 m</source>
        <translation>Höhe ±0,25 m</translation>
    </message>
    <message>
        <source>LB + RB + Start (1 s)</source>
        <translation>LB + RB + Start (1 s)</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOT-AUS</translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadSettingsDialog</name>
    <message>
        <source>Gamepad settings</source>
        <translation>Gamepad-Einstellungen</translation>
    </message>
    <message>
        <source>Deflection (fraction of full travel) that still counts as centred</source>
        <translation>Auslenkung (Anteil des vollen Wegs), die noch als Mitte gilt</translation>
    </message>
    <message>
        <source>0 = linear, 1 = cubic: finer control near the centre</source>
        <translation>0 = linear, 1 = kubisch: feinere Steuerung nahe der Mitte</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Controller</translation>
    </message>
    <message>
        <source>Deadzone</source>
        <translation>Totzone</translation>
    </message>
    <message>
        <source>Expo</source>
        <translation>Expo</translation>
    </message>
</context>
<context>
    <name>kestrel::station::InspectorWindow</name>
    <message>
        <source>Open cloud…</source>
        <translation>Punktwolke öffnen…</translation>
    </message>
    <message>
        <source>&amp;Open cloud…</source>
        <translation>Punktwolke ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>%1: %2 points</source>
        <translation>%1: %2 Punkte</translation>
    </message>
    <message>
        <source>Open cloud</source>
        <translation>Punktwolke öffnen</translation>
    </message>
    <message>
        <source>Clouds (*.ply *.pcd *.csv *.xyz)</source>
        <translation>Punktwolken (*.ply *.pcd *.csv *.xyz)</translation>
    </message>
    <message>
        <source>Kestrel inspector — 3D map</source>
        <translation>Kestrel-Inspektor — 3D-Karte</translation>
    </message>
    <message>
        <source>&amp;Inspector</source>
        <translation>&amp;Inspektor</translation>
    </message>
    <message>
        <source>&amp;3D view</source>
        <translation>&amp;3D-Ansicht</translation>
    </message>
    <message>
        <source>&amp;Export map…</source>
        <translation>Karte &amp;exportieren…</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Seitenansicht</translation>
    </message>
    <message>
        <source>Perspective</source>
        <translation>Perspektive</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Flat</source>
        <translation>Einfarbig</translation>
    </message>
    <message>
        <source>Height range</source>
        <translation>Höhenbereich</translation>
    </message>
    <message>
        <source>Point size</source>
        <translation>Punktgröße</translation>
    </message>
    <message>
        <source>Depth shading</source>
        <translation>Tiefenschattierung</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <source>Click a point to read its coordinates; Ctrl+click a second to measure. Drag: orbit; Shift+drag: pan; wheel: zoom.</source>
        <translation>Punkt anklicken, um seine Koordinaten zu lesen; Strg+Klick auf einen zweiten misst den Abstand. Ziehen: umkreisen; Umschalt+Ziehen: verschieben; Mausrad: zoomen.</translation>
    </message>
    <message>
        <source>Point: x %1 m, y %2 m, z %3 m</source>
        <translation>Punkt: x %1 m, y %2 m, z %3 m</translation>
    </message>
    <message>
        <source>Distance %1 m (horizontal %2 m, vertical %3 m)</source>
        <translation>Abstand %1 m (horizontal %2 m, vertikal %3 m)</translation>
    </message>
    <message>
        <source>%1: unknown format (use .ply, .pcd, .csv or .xyz)</source>
        <translation>%1: unbekanntes Format (.ply, .pcd, .csv oder .xyz verwenden)</translation>
    </message>
    <message>
        <source>The map is empty: nothing to export.</source>
        <translation>Die Karte ist leer: nichts zu exportieren.</translation>
    </message>
    <message>
        <source>Export map</source>
        <translation>Karte exportieren</translation>
    </message>
    <message>
        <source>PLY (*.ply);;PCD (*.pcd);;XYZ CSV (*.csv *.xyz)</source>
        <translation>PLY (*.ply);;PCD (*.pcd);;XYZ-CSV (*.csv *.xyz)</translation>
    </message>
    <message>
        <source>Post-processing cancelled.</source>
        <translation>Nachbearbeitung abgebrochen.</translation>
    </message>
    <message>
        <source>Dose rate</source>
        <translation>Dosisleistung</translation>
    </message>
    <message>
        <source>Dose range</source>
        <translation>Dosisbereich</translation>
    </message>
    <message>
        <source>Open flight log…</source>
        <translation>Fluglog öffnen…</translation>
    </message>
    <message>
        <source>Post-process…</source>
        <translation>Nachbearbeiten…</translation>
    </message>
    <message>
        <source>Open &amp;flight log…</source>
        <translation>&amp;Fluglog öffnen…</translation>
    </message>
    <message>
        <source>&amp;Post-process the flight log…</source>
        <translation>Fluglog &amp;nachbearbeiten…</translation>
    </message>
    <message>
        <source>Export &amp;opened cloud…</source>
        <translation>&amp;Geöffnete Punktwolke exportieren…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Post-processing: outlier removal and voxel grid…</source>
        <translation>Nachbearbeitung: Ausreißerentfernung und Voxelraster…</translation>
    </message>
    <message>
        <source>Post-processing: re-running SLAM over every sweep…</source>
        <translation>Nachbearbeitung: SLAM läuft erneut über jeden Scan…</translation>
    </message>
    <message>
        <source>%1: %2 points re-projected from the recorded scans</source>
        <translation>%1: %2 Punkte, aus den aufgezeichneten Scans zurückprojiziert</translation>
    </message>
    <message>
        <source>%1: %2 points, post-processed</source>
        <translation>%1: %2 Punkte, nachbearbeitet</translation>
    </message>
    <message>
        <source>Dose rate recorded; hottest: %1</source>
        <translation>Dosisleistung aufgezeichnet; höchste: %1</translation>
    </message>
    <message>
        <source>No dose rate recorded in this flight.</source>
        <translation>In diesem Flug wurde keine Dosisleistung aufgezeichnet.</translation>
    </message>
    <message>
        <source>No cloud is open: nothing to export.</source>
        <translation>Keine Punktwolke geöffnet: nichts zu exportieren.</translation>
    </message>
    <message>
        <source>Export opened cloud</source>
        <translation>Geöffnete Punktwolke exportieren</translation>
    </message>
    <message>
        <source>A post-processing job is running: cancel it first.</source>
        <translation>Eine Nachbearbeitung läuft: zuerst abbrechen.</translation>
    </message>
    <message>
        <source>%1 µSv/h at (%2, %3, %4) m</source>
        <translation>%1 µSv/h bei (%2, %3, %4) m</translation>
    </message>
    <message>
        <source>Open flight log</source>
        <translation>Fluglog öffnen</translation>
    </message>
    <message>
        <source>Black-box logs (*.kbb)</source>
        <translation>Blackbox-Logs (*.kbb)</translation>
    </message>
    <message>
        <source>Open a flight log first.</source>
        <translation>Zuerst ein Fluglog öffnen.</translation>
    </message>
    <message>
        <source>A post-processing job is already running.</source>
        <translation>Es läuft bereits eine Nachbearbeitung.</translation>
    </message>
    <message>
        <source>cannot create a temporary directory: %1</source>
        <translation>kann kein temporäres Verzeichnis anlegen: %1</translation>
    </message>
    <message>
        <source>Post-process</source>
        <translation>Nachbearbeiten</translation>
    </message>
    <message>
        <source>Post-processed: %1 points.</source>
        <translation>Nachbearbeitet: %1 Punkte.</translation>
    </message>
    <message>
        <source>not measured within %1 m</source>
        <translation>nicht innerhalb von %1 m gemessen</translation>
    </message>
    <message>
        <source>&amp;Compare inspections…</source>
        <translation>Inspektionen &amp;vergleichen…</translation>
    </message>
    <message>
        <source>Live dose rate: no samples on this link.</source>
        <translation>Live-Dosisleistung: keine Messwerte auf dieser Verbindung.</translation>
    </message>
    <message>
        <source>Live dose rate: %1 samples; hottest %2 µSv/h at (%3, %4, %5) m</source>
        <translation>Live-Dosisleistung: %1 Messwerte; höchster %2 µSv/h bei (%3, %4, %5) m</translation>
    </message>
    <message>
        <source>%1: %2 points.</source>
        <translation>%1: %2 Punkte.</translation>
    </message>
    <message>
        <source>Auto</source>
        <translation>Auto</translation>
    </message>
    <message>
        <source>Range the dose colours from 0 to the hottest rate measured, rounded up; untick to set the range by hand.</source>
        <translation>Die Dosisfarben von 0 bis zur höchsten gemessenen Dosisleistung (aufgerundet) skalieren; abwählen, um den Bereich von Hand festzulegen.</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>%1 wird geladen…</translation>
    </message>
    <message>
        <source>%1 µSv/h
(%2, %3, %4) m</source>
        <translation>%1 µSv/h
(%2, %3, %4) m</translation>
    </message>
</context>
<context>
    <name>kestrel::station::LiveDoseSources</name>
    <message>
        <source>A live estimate is already running.</source>
        <translation>Eine Live-Schätzung läuft bereits.</translation>
    </message>
    <message>
        <source>%1 dose readings so far: at least %2 are needed for an estimate.</source>
        <translation>Bisher %1 Dosismesswerte: für eine Schätzung sind mindestens %2 nötig.</translation>
    </message>
    <message>
        <source>cannot create a temporary directory: %1</source>
        <translation>kann kein temporäres Verzeichnis anlegen: %1</translation>
    </message>
    <message numerus="yes">
        <source>Live, from %n dose readings: %1</source>
        <translation>
            <numerusform>Live, aus %n Dosismesswert: %1</numerusform>
            <numerusform>Live, aus %n Dosismesswerten: %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kestrel::station::LogChooserDialog</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>Downloading %1: %2 of %3</source>
        <translation>Lade %1 herunter: %2 von %3</translation>
    </message>
    <message>
        <source>Downloaded and verified (SHA-256): %1</source>
        <translation>Heruntergeladen und geprüft (SHA-256): %1</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Download flight logs</source>
        <translation>Flugprotokolle herunterladen</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Flight</source>
        <translation>Flug</translation>
    </message>
    <message>
        <source>Folder to download into</source>
        <translation>Zielordner für den Download</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Durchsuchen…</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>&amp;Aktualisieren</translation>
    </message>
    <message>
        <source>&amp;Download</source>
        <translation>&amp;Herunterladen</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>Abb&amp;rechen</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <source>A log download is running.</source>
        <translation>Ein Protokoll-Download läuft.</translation>
    </message>
    <message>
        <source>Not connected to a vehicle.</source>
        <translation>Nicht mit einem Fahrzeug verbunden.</translation>
    </message>
    <message>
        <source>Asking the vehicle for its logs…</source>
        <translation>Frage das Fahrzeug nach seinen Protokollen…</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>wird aufgezeichnet</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message numerus="yes">
        <source>%n log(s) on the vehicle. The most recent flight&apos;s log is checked.</source>
        <translation>
            <numerusform>%n Protokoll auf dem Fahrzeug. Das Protokoll des letzten Flugs ist ausgewählt.</numerusform>
            <numerusform>%n Protokolle auf dem Fahrzeug. Das Protokoll des letzten Flugs ist ausgewählt.</numerusform>
        </translation>
    </message>
    <message>
        <source>The vehicle has no flight log.</source>
        <translation>Das Fahrzeug hat kein Flugprotokoll.</translation>
    </message>
    <message numerus="yes">
        <source>%n log(s) on the vehicle; none is known to hold a flight: check the ones to download.</source>
        <translation>
            <numerusform>%n Protokoll auf dem Fahrzeug; von keinem ist bekannt, dass es einen Flug enthält: die gewünschten auswählen.</numerusform>
            <numerusform>%n Protokolle auf dem Fahrzeug; von keinem ist bekannt, dass es einen Flug enthält: die gewünschten auswählen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Download the flight logs into</source>
        <translation>Flugprotokolle herunterladen nach</translation>
    </message>
    <message>
        <source>Check at least one log to download.</source>
        <translation>Mindestens ein Protokoll zum Herunterladen auswählen.</translation>
    </message>
    <message>
        <source>Choose a folder to download into.</source>
        <translation>Einen Zielordner wählen.</translation>
    </message>
    <message numerus="yes">
        <source>Downloading %n log(s)…</source>
        <translation>
            <numerusform>Lade %n Protokoll herunter…</numerusform>
            <numerusform>Lade %n Protokolle herunter…</numerusform>
        </translation>
    </message>
    <message>
        <source>not known</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>%1 so far</source>
        <translation>%1 bisher</translation>
    </message>
    <message>
        <source>not known (the vehicle does not say)</source>
        <translation>unbekannt (das Fahrzeug sagt es nicht)</translation>
    </message>
    <message>
        <source>no flight (on the ground only)</source>
        <translation>kein Flug (nur am Boden)</translation>
    </message>
    <message>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <source>in flight now: take-off at %1, %2 airborne so far</source>
        <translation>jetzt im Flug: Start um %1, bisher %2 in der Luft</translation>
    </message>
    <message>
        <source>flight: take-off at %1, %2 airborne</source>
        <translation>Flug: Start um %1, %2 in der Luft</translation>
    </message>
    <message numerus="yes">
        <source> (%n take-offs)</source>
        <translation>
            <numerusform> (%n Start)</numerusform>
            <numerusform> (%n Starts)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kestrel::station::LogDownload</name>
    <message>
        <source>cannot create the folder %1</source>
        <translation>Der Ordner %1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>the link is not connected</source>
        <translation>Die Verbindung besteht nicht</translation>
    </message>
    <message>
        <source>the link was lost; start again to resume</source>
        <translation>Die Verbindung ist abgerissen; erneut starten, um fortzusetzen</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>unexpected LOGDATA line for %1 at %2</source>
        <translation>unerwartete LOGDATA-Zeile für %1 bei %2</translation>
    </message>
    <message>
        <source>LOGDATA with bad base64 for %1</source>
        <translation>LOGDATA mit ungültigem Base64 für %1</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>the daemon refused: %1</source>
        <translation>der Daemon lehnt ab: %1</translation>
    </message>
    <message>
        <source>unexpected reply: %1</source>
        <translation>unerwartete Antwort: %1</translation>
    </message>
    <message>
        <source>the daemon has no black-box log</source>
        <translation>der Daemon hat kein Flugschreiber-Log</translation>
    </message>
    <message>
        <source>cannot read back %1</source>
        <translation>%1 kann nicht zurückgelesen werden</translation>
    </message>
    <message>
        <source>%1: checksum mismatch (SHA-256 of the local copy differs from the daemon&apos;s); the local copy was removed, start again</source>
        <translation>%1: Prüfsumme stimmt nicht (SHA-256 der lokalen Kopie weicht von der des Daemons ab); die lokale Kopie wurde gelöscht, bitte erneut starten</translation>
    </message>
    <message>
        <source>%1 can no longer be fetched from the vehicle (deleted since it was listed?): %2</source>
        <translation>%1 kann nicht mehr vom Fahrzeug geholt werden (seit der Liste gelöscht?): %2</translation>
    </message>
    <message>
        <source>no log on the vehicle is known to hold a flight; choose one by name</source>
        <translation>von keinem Protokoll auf dem Fahrzeug ist bekannt, dass es einen Flug enthält; eines per Name wählen</translation>
    </message>
    <message>
        <source>the vehicle no longer lists the log %1 (deleted since it was listed?)</source>
        <translation>das Fahrzeug listet das Protokoll %1 nicht mehr (seit der Liste gelöscht?)</translation>
    </message>
    <message>
        <source>the vehicle lists only one of the two files of the log %1</source>
        <translation>das Fahrzeug listet nur eine der beiden Dateien des Protokolls %1</translation>
    </message>
</context>
<context>
    <name>kestrel::station::MainWindow</name>
    <message>
        <source>%1: no reply (the connection ended)</source>
        <translation>%1: keine Antwort (die Verbindung wurde beendet)</translation>
    </message>
    <message>
        <source>game controllers unavailable: %1</source>
        <translation>Gamecontroller nicht verfügbar: %1</translation>
    </message>
    <message>
        <source>%1 connected</source>
        <translation>%1 verbunden</translation>
    </message>
    <message>
        <source>%1 disconnected: HOLD sent, the vehicle holds its position</source>
        <translation>%1 getrennt: HOLD gesendet, das Fahrzeug hält seine Position</translation>
    </message>
    <message>
        <source>About Kestrel station</source>
        <translation>Über Kestrel-Station</translation>
    </message>
    <message>
        <source>Kestrel ground station %1: talks RLLC to kestrel-onboard.</source>
        <translation>Kestrel-Bodenstation %1: spricht RLLC mit kestrel-onboard.</translation>
    </message>
    <message>
        <source>&amp;Connection</source>
        <translation>&amp;Verbindung</translation>
    </message>
    <message>
        <source>&amp;Connect…</source>
        <translation>&amp;Verbinden…</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Trennen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Vehicle</source>
        <translation>&amp;Fahrzeug</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <source>&amp;Gamepad…</source>
        <translation>&amp;Gamepad…</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts…</source>
        <translation>&amp;Tastenkürzel…</translation>
    </message>
    <message>
        <source>&amp;Gamepad layout…</source>
        <translation>&amp;Gamepad-Belegung…</translation>
    </message>
    <message>
        <source>&amp;About…</source>
        <translation>Ü&amp;ber…</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message numerus="yes">
        <source>%1 refused (%2): %3 — %n time(s) more</source>
        <translation>
            <numerusform>%1 abgelehnt (%2): %3 — %n weiteres Mal</numerusform>
            <numerusform>%1 abgelehnt (%2): %3 — %n weitere Male</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 refused (%2): %3</source>
        <translation>%1 abgelehnt (%2): %3</translation>
    </message>
    <message>
        <source>%1 not sent: %2</source>
        <translation>%1 nicht gesendet: %2</translation>
    </message>
    <message>
        <source>Kestrel station — %1</source>
        <translation>Kestrel-Station — %1</translation>
    </message>
    <message>
        <source>Kestrel station — not connected</source>
        <translation>Kestrel-Station — nicht verbunden</translation>
    </message>
    <message>
        <source>none connected</source>
        <translation>keiner angeschlossen</translation>
    </message>
    <message>
        <source>unavailable</source>
        <translation>nicht verfügbar</translation>
    </message>
    <message>
        <source>Connect to kestrel-onboard</source>
        <translation>Mit kestrel-onboard verbinden</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>RLLC key file</source>
        <translation>RLLC-Schlüsseldatei</translation>
    </message>
    <message>
        <source>Address (host:port)</source>
        <translation>Adresse (Host:Port)</translation>
    </message>
    <message>
        <source>Key file</source>
        <translation>Schlüsseldatei</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>emergency stop chord held: sending ESTOP CONFIRM</source>
        <translation>Not-Aus-Kombination gehalten: sende ESTOP CONFIRM</translation>
    </message>
    <message>
        <source>Take-off height %1 m: press Take off</source>
        <translation>Starthöhe %1 m: „Starten“ drücken</translation>
    </message>
    <message>
        <source>TLS (kestrel-onboard --tls)</source>
        <translation>TLS (kestrel-onboard --tls)</translation>
    </message>
    <message>
        <source>SHA-256 from the daemon&apos;s log: AB:CD:…</source>
        <translation>SHA-256 aus dem Log des Daemons: AB:CD:…</translation>
    </message>
    <message>
        <source>Certificate fingerprint</source>
        <translation>Zertifikat-Fingerabdruck</translation>
    </message>
    <message>
        <source>The certificate fingerprint must be 64 hex digits (pairs may be separated by &apos;:&apos;).</source>
        <translation>Der Zertifikat-Fingerabdruck muss aus 64 Hexadezimalziffern bestehen (Paare dürfen durch &apos;:&apos; getrennt sein).</translation>
    </message>
    <message>
        <source>V&amp;iew</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>Kestrel station — replay of %1</source>
        <translation>Kestrel-Station — Wiedergabe von %1</translation>
    </message>
    <message>
        <source>Replay: nothing is sent to a vehicle</source>
        <translation>Wiedergabe: an kein Fahrzeug wird etwas gesendet</translation>
    </message>
</context>
<context>
    <name>kestrel::station::PilotSeatControls</name>
    <message>
        <source>connected as observer: the vehicle obeys only the pilot. To fly, take the pilot seat (Vehicle menu).</source>
        <translation>als Beobachter verbunden: das Fahrzeug gehorcht nur dem Piloten. Zum Fliegen den Pilotensitz übernehmen (Menü Fahrzeug).</translation>
    </message>
    <message>
        <source>you are the pilot now</source>
        <translation>Sie sind jetzt der Pilot</translation>
    </message>
    <message>
        <source>you are an observer now: the pilot seat went to another station</source>
        <translation>Sie sind jetzt Beobachter: der Pilotensitz ging an eine andere Station</translation>
    </message>
    <message>
        <source>the pilot seat is free: the vehicle has no pilot</source>
        <translation>der Pilotensitz ist frei: das Fahrzeug hat keinen Piloten</translation>
    </message>
    <message>
        <source>station %1 asks for the pilot seat (Vehicle ▸ Hand over the pilot seat)</source>
        <translation>Station %1 bittet um den Pilotensitz (Fahrzeug ▸ Pilotensitz übergeben)</translation>
    </message>
    <message>
        <source>Take the pilot seat</source>
        <translation>Pilotensitz übernehmen</translation>
    </message>
    <message>
        <source>PILOT claim: fly the vehicle (only while nobody else is pilot)</source>
        <translation>PILOT claim: das Fahrzeug fliegen (nur solange niemand sonst Pilot ist)</translation>
    </message>
    <message>
        <source>Ask the pilot for the seat</source>
        <translation>Den Piloten um den Sitz bitten</translation>
    </message>
    <message>
        <source>PILOT request: the pilot may hand the seat over</source>
        <translation>PILOT request: der Pilot kann den Sitz übergeben</translation>
    </message>
    <message>
        <source>Hand over the pilot seat</source>
        <translation>Pilotensitz übergeben</translation>
    </message>
    <message>
        <source>PILOT grant: give the seat to the station that asked for it</source>
        <translation>PILOT grant: den Sitz der Station geben, die darum gebeten hat</translation>
    </message>
    <message>
        <source>Give up the pilot seat</source>
        <translation>Pilotensitz abgeben</translation>
    </message>
    <message>
        <source>PILOT release: the vehicle has no pilot and follows its link-loss rules</source>
        <translation>PILOT release: das Fahrzeug hat keinen Piloten und folgt seinen Regeln für Verbindungsverlust</translation>
    </message>
</context>
<context>
    <name>kestrel::station::ReplayBar</name>
    <message>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>Play / pause</source>
        <translation>Abspielen / Pause</translation>
    </message>
    <message>
        <source>Play or pause the replay (Space)</source>
        <translation>Wiedergabe starten oder anhalten (Leertaste)</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Feed the next recorded line and pause</source>
        <translation>Die nächste aufgezeichnete Zeile einspeisen und anhalten</translation>
    </message>
    <message>
        <source>Next message</source>
        <translation>Nächste Meldung</translation>
    </message>
    <message>
        <source>Jump to the next message of the flight</source>
        <translation>Zur nächsten Meldung des Flugs springen</translation>
    </message>
    <message>
        <source>Replay speed (0.1–10 × the flight&apos;s time)</source>
        <translation>Wiedergabegeschwindigkeit (0,1–10 × die Zeit des Flugs)</translation>
    </message>
    <message>
        <source>Position in the flight: drag to seek</source>
        <translation>Position im Flug: zum Springen ziehen</translation>
    </message>
</context>
<context>
    <name>kestrel::station::ReplayLink</name>
    <message>
        <source>the log holds no session %1</source>
        <translation>das Log enthält keine Sitzung %1</translation>
    </message>
    <message>
        <source>malformed line in the log: %1</source>
        <translation>fehlerhafte Zeile im Log: %1</translation>
    </message>
    <message>
        <source>bad %1 in the log: %2</source>
        <translation>ungültiges %1 im Log: %2</translation>
    </message>
    <message>
        <source>the log holds neither an RLLC session nor flight data to replay</source>
        <translation>das Log enthält weder eine RLLC-Sitzung noch Flugdaten zum Abspielen</translation>
    </message>
</context>
<context>
    <name>kestrel::station::RoutePlannerFeed</name>
    <message>
        <source>Only the pilot can fly a route: take the pilot seat first (Vehicle menu)</source>
        <translation>Nur der Pilot kann eine Route fliegen: zuerst den Pilotensitz übernehmen (Menü Fahrzeug)</translation>
    </message>
    <message>
        <source>This vehicle does not plan routes around obstacles (an older kestrel-onboard): map clicks fly the straight line (GOTO)</source>
        <translation>Dieses Fahrzeug plant keine Routen um Hindernisse (ein älteres kestrel-onboard): Klicks in die Karte fliegen die gerade Linie (GOTO)</translation>
    </message>
</context>
<context>
    <name>kestrel::station::ShortcutsDialog</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Befehl</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Taste</translation>
    </message>
    <message>
        <source>Letter keys act when the RLLC command line does not have the focus. The emergency stop needs two presses of F12 within 3 s.</source>
        <translation>Buchstabentasten wirken, wenn die RLLC-Befehlszeile nicht den Fokus hat. Der Not-Aus braucht zwei Drücke auf F12 innerhalb von 3 s.</translation>
    </message>
</context>
<context>
    <name>kestrel::station::SimProcess</name>
    <message>
        <source>kestrel-onboard did not report &apos;listening&apos; within %1 s</source>
        <translation>kestrel-onboard hat innerhalb von %1 s nicht „listening“ gemeldet</translation>
    </message>
    <message>
        <source>cannot start %1: %2</source>
        <translation>%1 kann nicht gestartet werden: %2</translation>
    </message>
    <message>
        <source>no kestrel-onboard executable at %1 (use --onboard PATH)</source>
        <translation>kein ausführbares kestrel-onboard unter %1 (--onboard PFAD verwenden)</translation>
    </message>
    <message>
        <source>cannot create a temporary directory for the key: %1</source>
        <translation>temporäres Verzeichnis für den Schlüssel kann nicht angelegt werden: %1</translation>
    </message>
    <message>
        <source>cannot write the key file: %1</source>
        <translation>Schlüsseldatei kann nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>kestrel-onboard announced an unusable address: &apos;%1&apos;</source>
        <translation>kestrel-onboard hat eine unbrauchbare Adresse gemeldet: „%1“</translation>
    </message>
    <message>
        <source>kestrel-onboard crashed</source>
        <translation>kestrel-onboard ist abgestürzt</translation>
    </message>
    <message>
        <source>kestrel-onboard exited with code %1</source>
        <translation>kestrel-onboard wurde mit Code %1 beendet</translation>
    </message>
    <message>
        <source>%1; its stderr ends with:
%2</source>
        <translation>%1; seine Standardfehlerausgabe endet mit:
%2</translation>
    </message>
</context>
<context>
    <name>kestrel::station::SmokeTest</name>
    <message>
        <source>no TEL within %1 s (link: %2)</source>
        <translation>kein TEL innerhalb von %1 s (Verbindung: %2)</translation>
    </message>
    <message>
        <source>smoke-test: ok (first TEL after %1 ms)</source>
        <translation>smoke-test: ok (erstes TEL nach %1 ms)</translation>
    </message>
    <message>
        <source>login refused: %1</source>
        <translation>Anmeldung abgelehnt: %1</translation>
    </message>
    <message>
        <source>smoke-test: failed: %1</source>
        <translation>smoke-test: fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>kestrel::station::Station</name>
    <message>
        <source>kestrel-onboard listens on %1:%2</source>
        <translation>kestrel-onboard lauscht auf %1:%2</translation>
    </message>
    <message>
        <source>simulator: %1</source>
        <translation>Simulator: %1</translation>
    </message>
    <message>
        <source>starting %1 --sim %2</source>
        <translation>starte %1 --sim %2</translation>
    </message>
</context>
<context>
    <name>kestrel::station::StationControls</name>
    <message numerus="yes">
        <source>Emergency stop armed: press again within %n s to stop the motors</source>
        <translation>
            <numerusform>Not-Aus scharf: innerhalb von %n Sekunde erneut drücken, um die Motoren abzuschalten</numerusform>
            <numerusform>Not-Aus scharf: innerhalb von %n Sekunden erneut drücken, um die Motoren abzuschalten</numerusform>
        </translation>
    </message>
    <message>
        <source>Emergency stop disarmed (not confirmed in time)</source>
        <translation>Not-Aus entschärft (nicht rechtzeitig bestätigt)</translation>
    </message>
    <message>
        <source>Take off</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Land</source>
        <translation>Landen</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Halten</translation>
    </message>
    <message>
        <source>Rotate left 90°</source>
        <translation>90° links drehen</translation>
    </message>
    <message>
        <source>Rotate right 90°</source>
        <translation>90° rechts drehen</translation>
    </message>
    <message>
        <source>Height +0.25 m</source>
        <translation>Höhe +0,25 m</translation>
    </message>
    <message>
        <source>Height −0.25 m</source>
        <translation>Höhe −0,25 m</translation>
    </message>
    <message>
        <source>Velocity control</source>
        <translation>Geschwindigkeitssteuerung</translation>
    </message>
    <message>
        <source>CONFIRM emergency stop</source>
        <translation>Not-Aus BESTÄTIGEN</translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>Not-Aus</translation>
    </message>
    <message>
        <source>Take off to the height slider&apos;s target (1.0 m if none)</source>
        <translation>Auf die Zielhöhe des Höhenreglers starten (1,0 m ohne Vorgabe)</translation>
    </message>
    <message>
        <source>Descend and land where the vehicle is</source>
        <translation>Sinken und an der aktuellen Stelle landen</translation>
    </message>
    <message>
        <source>Stop and hold the current position</source>
        <translation>Anhalten und die aktuelle Position halten</translation>
    </message>
    <message>
        <source>Turn 90° anticlockwise</source>
        <translation>90° gegen den Uhrzeigersinn drehen</translation>
    </message>
    <message>
        <source>Turn 90° clockwise</source>
        <translation>90° im Uhrzeigersinn drehen</translation>
    </message>
    <message>
        <source>Raise the target by 0.25 m</source>
        <translation>Ziel um 0,25 m anheben</translation>
    </message>
    <message>
        <source>Lower the target by 0.25 m</source>
        <translation>Ziel um 0,25 m absenken</translation>
    </message>
    <message>
        <source>On: the gamepad&apos;s sticks fly the vehicle by velocity. Off: position control, sticks ignored</source>
        <translation>Ein: Die Sticks des Gamepads steuern das Fahrzeug über die Geschwindigkeit. Aus: Positionssteuerung, Sticks werden ignoriert</translation>
    </message>
    <message>
        <source>Motors off now. Press twice within 3 s: the first press arms, the second confirms</source>
        <translation>Motoren sofort aus. Zweimal innerhalb von 3 s drücken: Der erste Druck macht scharf, der zweite bestätigt</translation>
    </message>
    <message>
        <source>No telemetry yet: the current target height is unknown</source>
        <translation>Noch keine Telemetrie: Die aktuelle Zielhöhe ist unbekannt</translation>
    </message>
    <message>
        <source>No telemetry yet: the target height cannot be set</source>
        <translation>Noch keine Telemetrie: Die Zielhöhe kann nicht gesetzt werden</translation>
    </message>
</context>
<context>
    <name>kestrel::station::TcpLink</name>
    <message>
        <source>no login within %1 ms</source>
        <translation>keine Anmeldung innerhalb von %1 ms</translation>
    </message>
    <message>
        <source>a line from the server was longer than %1 bytes and was dropped</source>
        <translation>eine Zeile vom Server war länger als %1 Bytes und wurde verworfen</translation>
    </message>
    <message>
        <source>malformed line from the server during login: %1</source>
        <translation>fehlerhafte Zeile vom Server während der Anmeldung: %1</translation>
    </message>
    <message>
        <source>malformed line from the server: %1</source>
        <translation>fehlerhafte Zeile vom Server: %1</translation>
    </message>
    <message>
        <source>connection lost</source>
        <translation>Verbindung verloren</translation>
    </message>
    <message>
        <source>the server closed the connection during login</source>
        <translation>der Server hat die Verbindung während der Anmeldung geschlossen</translation>
    </message>
    <message>
        <source>bad ROLE: the first field must be pilot or observer</source>
        <translation>fehlerhaftes ROLE: das erste Feld muss pilot oder observer sein</translation>
    </message>
    <message>
        <source>connecting to %1 in plain text: anyone on the network path can read the telemetry and inject commands; use TLS (kestrel-onboard --tls) or a tunnel</source>
        <translation>Verbindung zu %1 im Klartext: jeder auf dem Netzwerkpfad kann die Telemetrie mitlesen und Befehle einschleusen; TLS (kestrel-onboard --tls) oder einen Tunnel verwenden</translation>
    </message>
    <message>
        <source>TLS: no certificate fingerprint is pinned for %1; the daemon presented %2. Compare it with the daemon&apos;s log line &quot;TLS certificate SHA-256 fingerprint&quot; and pin it to connect</source>
        <translation>TLS: für %1 ist kein Zertifikat-Fingerabdruck hinterlegt; der Daemon hat %2 vorgelegt. Mit der Logzeile des Daemons &quot;TLS certificate SHA-256 fingerprint&quot; vergleichen und hinterlegen, um zu verbinden</translation>
    </message>
    <message>
        <source>TLS: the certificate of %1 is not the pinned one (presented %2, pinned %3); the key was not sent. Someone may be intercepting the link; if the daemon&apos;s certificate was replaced, pin the new fingerprint</source>
        <translation>TLS: das Zertifikat von %1 ist nicht das hinterlegte (vorgelegt %2, hinterlegt %3); der Schlüssel wurde nicht gesendet. Möglicherweise fängt jemand die Verbindung ab; wurde das Zertifikat des Daemons ersetzt, den neuen Fingerabdruck hinterlegen</translation>
    </message>
    <message>
        <source>TLS: %1</source>
        <translation>TLS: %1</translation>
    </message>
    <message>
        <source>bad %1: %2</source>
        <translation>ungültige Zeile %1: %2</translation>
    </message>
</context>
<context>
    <name>kestrel::station::TelemetryPanel</name>
    <message>
        <source>Time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <source>Position x y z [m]</source>
        <translation>Position x y z [m]</translation>
    </message>
    <message>
        <source>Roll pitch yaw [°]</source>
        <translation>Rollen Nicken Gieren [°]</translation>
    </message>
    <message>
        <source>Target x y z [m]</source>
        <translation>Ziel x y z [m]</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source>Battery [%]</source>
        <translation>Akku [%]</translation>
    </message>
    <message>
        <source>TEL rate [Hz]</source>
        <translation>TEL-Rate [Hz]</translation>
    </message>
</context>
<context>
    <name>kestrel::station::ToolJob</name>
    <message>
        <source>cannot start %1: %2</source>
        <translation>%1 kann nicht gestartet werden: %2</translation>
    </message>
    <message>
        <source>another job is still running</source>
        <translation>ein anderer Auftrag läuft noch</translation>
    </message>
    <message>
        <source>no kestrel-tool executable at %1</source>
        <translation>keine ausführbare Datei kestrel-tool unter %1</translation>
    </message>
    <message>
        <source>%1 crashed%2</source>
        <translation>%1 ist abgestürzt%2</translation>
    </message>
    <message>
        <source>%1 exited with code %2%3</source>
        <translation>%1 wurde mit Code %2 beendet%3</translation>
    </message>
</context>
<context>
    <name>kestrel::station::Translations</name>
    <message>
        <source>unknown language &apos;%1&apos; (available: %2)</source>
        <translation>unbekannte Sprache „%1“ (verfügbar: %2)</translation>
    </message>
    <message>
        <source>the translation %1 is missing</source>
        <translation>die Übersetzung %1 fehlt</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::ArtificialHorizon</name>
    <message>
        <source>Artificial horizon: roll, pitch and heading</source>
        <translation>Künstlicher Horizont: Rollen, Nicken und Kurs</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::ConnectionIndicator</name>
    <message>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Verbinde…</translation>
    </message>
    <message>
        <source>Authenticating…</source>
        <translation>Anmeldung…</translation>
    </message>
    <message>
        <source>Connected as %1</source>
        <translation>Verbunden als %1</translation>
    </message>
    <message>
        <source>Connection lost</source>
        <translation>Verbindung verloren</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message numerus="yes">
        <source>%1 — reconnecting in %n s</source>
        <translation>
            <numerusform>%1 — neuer Versuch in %n s</numerusform>
            <numerusform>%1 — neuer Versuch in %n s</numerusform>
        </translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>Replay: %1</source>
        <translation>Wiedergabe: %1</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::DeviceTableModel</name>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Driver</source>
        <translation>Treiber</translation>
    </message>
    <message>
        <source>Endpoint</source>
        <translation>Anschluss</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation>Firmware</translation>
    </message>
    <message>
        <source>Serial</source>
        <translation>Seriennummer</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>Rate (Hz)</source>
        <translation>Rate (Hz)</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Messwerte</translation>
    </message>
    <message>
        <source>Errors</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Last sample</source>
        <translation>Letzter Messwert</translation>
    </message>
    <message>
        <source>Last error</source>
        <translation>Letzter Fehler</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::DevicesView</name>
    <message numerus="yes">
        <source>%n device(s), updated every second while this panel is open</source>
        <translation>
            <numerusform>%n Gerät, jede Sekunde aktualisiert, solange dieses Fenster offen ist</numerusform>
            <numerusform>%n Geräte, jede Sekunde aktualisiert, solange dieses Fenster offen ist</numerusform>
        </translation>
    </message>
    <message>
        <source>Waiting for the vehicle&apos;s report…</source>
        <translation>Warte auf den Bericht des Fluggeräts…</translation>
    </message>
    <message>
        <source>No report for %1 s: the values shown are old</source>
        <translation>Seit %1 s kein Bericht: die angezeigten Werte sind alt</translation>
    </message>
    <message>
        <source>Not connected: the values shown are from the last connection</source>
        <translation>Nicht verbunden: die angezeigten Werte stammen von der letzten Verbindung</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <source>No devices: this vehicle reports none. The simulator in process (kestrel-onboard --sim) has no device components.</source>
        <translation>Keine Geräte: dieses Fluggerät meldet keine. Der Simulator im Prozess (kestrel-onboard --sim) hat keine Gerätekomponenten.</translation>
    </message>
    <message>
        <source>Actuator %1: %2</source>
        <translation>Aktor %1: %2</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(ohne Namen)</translation>
    </message>
    <message>
        <source>(no state)</source>
        <translation>(kein Zustand)</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::HeightSlider</name>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>New target height; Enter confirms, Esc cancels</source>
        <translation>Neue Zielhöhe; Enter bestätigt, Esc bricht ab</translation>
    </message>
    <message>
        <source>Set height</source>
        <translation>Höhe setzen</translation>
    </message>
    <message>
        <source>Send the proposed target height</source>
        <translation>Die vorgeschlagene Zielhöhe senden</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MapToolbar</name>
    <message>
        <source>Rotate North Up</source>
        <translation>Norden oben</translation>
    </message>
    <message>
        <source>On: world +x points up. Off: the vehicle&apos;s heading points up.</source>
        <translation>Ein: Welt-+x zeigt nach oben. Aus: Der Kurs des Fahrzeugs zeigt nach oben.</translation>
    </message>
    <message>
        <source>Disp. Trails</source>
        <translation>Spur anz.</translation>
    </message>
    <message>
        <source>Show the breadcrumb trail</source>
        <translation>Die zurückgelegte Spur anzeigen</translation>
    </message>
    <message>
        <source>Disp. Heading</source>
        <translation>Kurs anz.</translation>
    </message>
    <message>
        <source>Show the heading line</source>
        <translation>Die Kurslinie anzeigen</translation>
    </message>
    <message>
        <source>Disp. Position</source>
        <translation>Position anz.</translation>
    </message>
    <message>
        <source>Show the vehicle&apos;s coordinates</source>
        <translation>Die Koordinaten des Fahrzeugs anzeigen</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Folgen</translation>
    </message>
    <message>
        <source>Keep the vehicle in the centre</source>
        <translation>Das Fahrzeug in der Mitte halten</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Messen</translation>
    </message>
    <message>
        <source>Drag (or click twice) to measure a distance; Shift does the same in any mode</source>
        <translation>Ziehen (oder zweimal klicken), um eine Strecke zu messen; Umschalt tut dasselbe in jedem Modus</translation>
    </message>
    <message>
        <source>+</source>
        <translation>+</translation>
    </message>
    <message>
        <source>Zoom in</source>
        <translation>Vergrößern</translation>
    </message>
    <message>
        <source>−</source>
        <translation>−</translation>
    </message>
    <message>
        <source>Zoom out</source>
        <translation>Verkleinern</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MapView</name>
    <message>
        <source>avoidance: stopped</source>
        <translation>Ausweichen: angehalten</translation>
    </message>
    <message>
        <source>avoidance: centring</source>
        <translation>Ausweichen: zentriert</translation>
    </message>
    <message>
        <source>Go here? (x %1 m, y %2 m) — Enter/click again to confirm, Esc to cancel</source>
        <translation>Hierhin fliegen? (x %1 m, y %2 m) — Enter/erneut klicken bestätigt, Esc bricht ab</translation>
    </message>
    <message>
        <source>(%1, %2) m is outside the geofence x %3…%4 m, y %5…%6 m</source>
        <translation>(%1, %2) m liegt außerhalb des Geofence x %3…%4 m, y %5…%6 m</translation>
    </message>
    <message>
        <source>x %1 m, y %2 m, ψ %3°</source>
        <translation>x %1 m, y %2 m, ψ %3°</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MessageLogModel</name>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MessageLogView</name>
    <message>
        <source>General</source>
        <translation>Allgemein</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Warnungen</translation>
    </message>
    <message>
        <source>Errors</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Fatals</source>
        <translation>Fatal</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>Sicherheit</translation>
    </message>
    <message>
        <source>Server</source>
        <translation>Server</translation>
    </message>
    <message>
        <source>Broadcaster</source>
        <translation>Broadcaster</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>RLLC</source>
        <translation>RLLC</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Fatal</source>
        <translation>Fatal</translation>
    </message>
    <message>
        <source>All sources</source>
        <translation>Alle Quellen</translation>
    </message>
    <message>
        <source>Show only this source</source>
        <translation>Nur diese Quelle zeigen</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>Kopieren</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <extracomment>A message-log tab: its name and how many messages it holds.</extracomment>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Info %1 · Warning %2 · Error %3 · Fatal %4 — showing %5 of %6</source>
        <translation>Info %1 · Warnung %2 · Fehler %3 · Fatal %4 — %5 von %6 angezeigt</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::RllcConsole</name>
    <message>
        <source>Copy all</source>
        <translation>Alles kopieren</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Mitlaufen</translation>
    </message>
    <message>
        <source>Keep the newest line in view</source>
        <translation>Die neueste Zeile sichtbar halten</translation>
    </message>
    <message>
        <source>Show TEL</source>
        <translation>TEL zeigen</translation>
    </message>
    <message>
        <source>Show the telemetry lines (25 Hz)</source>
        <translation>Die Telemetriezeilen zeigen (25 Hz)</translation>
    </message>
    <message>
        <source>RLLC command, e.g. PING</source>
        <translation>RLLC-Befehl, z. B. PING</translation>
    </message>
    <message numerus="yes">
        <source>%n TEL line(s) hidden</source>
        <translation>
            <numerusform>%n TEL-Zeile ausgeblendet</numerusform>
            <numerusform>%n TEL-Zeilen ausgeblendet</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::RouteConfirmBar</name>
    <message>
        <source>Route around obstacles: %1 legs, %2 m</source>
        <translation>Route um Hindernisse: %1 Teilstrecken, %2 m</translation>
    </message>
    <message>
        <source>Straight route: %1 m</source>
        <translation>Gerade Route: %1 m</translation>
    </message>
    <message>
        <source>Fly route</source>
        <translation>Route fliegen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Fly this route, leg by leg</source>
        <translation>Diese Route fliegen, Teilstrecke für Teilstrecke</translation>
    </message>
    <message>
        <source>Forget this route; the vehicle does not move</source>
        <translation>Diese Route verwerfen; das Fahrzeug bewegt sich nicht</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::WarningLights</name>
    <message>
        <source>Click a light to show its messages and acknowledge it</source>
        <translation>Eine Leuchte anklicken, um ihre Meldungen zu zeigen und sie zu quittieren</translation>
    </message>
    <message>
        <source>Warning (%1)</source>
        <translation>Warnung (%1)</translation>
    </message>
    <message>
        <source>Error (%1)</source>
        <translation>Fehler (%1)</translation>
    </message>
    <message>
        <source>Fatal (%1)</source>
        <translation>Fatal (%1)</translation>
    </message>
</context>
<context>
    <name>options</name>
    <message>
        <source>&apos;%1&apos; is not HOST:PORT</source>
        <translation>„%1“ ist nicht HOST:PORT</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no port in 1..65535</source>
        <translation>„%1“ hat keinen Port in 1..65535</translation>
    </message>
    <message>
        <source>Kestrel ground station: talks RLLC to kestrel-onboard.</source>
        <translation>Kestrel-Bodenstation: spricht RLLC mit kestrel-onboard.</translation>
    </message>
    <message>
        <source>Connect to a running kestrel-onboard.</source>
        <translation>Mit einem laufenden kestrel-onboard verbinden.</translation>
    </message>
    <message>
        <source>The RLLC key file (with --connect).</source>
        <translation>Die RLLC-Schlüsseldatei (mit --connect).</translation>
    </message>
    <message>
        <source>Start kestrel-onboard --sim as a child on a free loopback port with a fresh key and connect to it. Optional argument: the scenario (default arena), e.g. --sim=arena or --sim arena.</source>
        <translation>kestrel-onboard --sim als Kindprozess auf einem freien Loopback-Port mit einem neuen Schlüssel starten und sich damit verbinden. Optionales Argument: das Szenario (Standard arena), z. B. --sim=arena oder --sim arena.</translation>
    </message>
    <message>
        <source>The kestrel-onboard binary for --sim (default: next to this program).</source>
        <translation>Das kestrel-onboard-Programm für --sim (Standard: neben diesem Programm).</translation>
    </message>
    <message>
        <source>Connect, wait for the first TEL (20 s at most), print the result and exit: 0 on success, 1 with the reason.</source>
        <translation>Verbinden, auf das erste TEL warten (höchstens 20 s), das Ergebnis ausgeben und beenden: 0 bei Erfolg, 1 mit dem Grund.</translation>
    </message>
    <message>
        <source>User interface language: en, de or fr (default: the last one chosen in the Language menu, else en).</source>
        <translation>Sprache der Oberfläche: en, de oder fr (Standard: die zuletzt im Menü „Sprache“ gewählte, sonst en).</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation>unerwartetes Argument „%1“</translation>
    </message>
    <message>
        <source>--lang: unknown language &apos;%1&apos; (available: en, de, fr)</source>
        <translation>--lang: unbekannte Sprache „%1“ (verfügbar: en, de, fr)</translation>
    </message>
    <message>
        <source>--sim and --connect exclude each other</source>
        <translation>--sim und --connect schließen sich gegenseitig aus</translation>
    </message>
    <message>
        <source>--connect needs --key-file</source>
        <translation>--connect braucht --key-file</translation>
    </message>
    <message>
        <source>--smoke-test needs --sim or --connect</source>
        <translation>--smoke-test braucht --sim oder --connect</translation>
    </message>
    <message>
        <source>Write the mission report of a black-box flight log (figures as PNG, report.pdf, summary.txt/.json) into the folder given by -o, then exit. Needs no display.</source>
        <translation>Den Missionsbericht eines Flugschreiber-Logs (Grafiken als PNG, report.pdf, summary.txt/.json) in den mit -o angegebenen Ordner schreiben und beenden. Braucht keinen Bildschirm.</translation>
    </message>
    <message>
        <source>The folder for --report.</source>
        <translation>Der Ordner für --report.</translation>
    </message>
    <message>
        <source>--report needs -o DIR</source>
        <translation>--report braucht -o ORDNER</translation>
    </message>
    <message>
        <source>-o is only used with --report</source>
        <translation>-o gilt nur zusammen mit --report</translation>
    </message>
    <message>
        <source>Replay a black-box flight log in the station&apos;s window (timeline at the bottom; nothing is sent to a vehicle).</source>
        <translation>Ein Flugschreiber-Protokoll im Fenster der Station abspielen (Zeitleiste unten; nichts wird an ein Fahrzeug gesendet).</translation>
    </message>
    <message>
        <source>With --replay: the daemon session to replay (default: the first pilot).</source>
        <translation>Mit --replay: die abzuspielende Sitzung des Daemons (Vorgabe: der erste Pilot).</translation>
    </message>
    <message>
        <source>--replay-session needs --replay and a session number</source>
        <translation>--replay-session braucht --replay und eine Sitzungsnummer</translation>
    </message>
    <message>
        <source>--replay excludes --sim, --connect and --report</source>
        <translation>--replay schließt --sim, --connect und --report aus</translation>
    </message>
    <message>
        <source>Connect over TLS (kestrel-onboard --tls); needs --tls-fingerprint.</source>
        <translation>Über TLS verbinden (kestrel-onboard --tls); benötigt --tls-fingerprint.</translation>
    </message>
    <message>
        <source>The SHA-256 fingerprint of the daemon&apos;s certificate to pin (the daemon logs it at start), with --tls.</source>
        <translation>Der zu hinterlegende SHA-256-Fingerabdruck des Daemon-Zertifikats (der Daemon protokolliert ihn beim Start), mit --tls.</translation>
    </message>
    <message>
        <source>--tls and --tls-fingerprint need --connect</source>
        <translation>--tls und --tls-fingerprint benötigen --connect</translation>
    </message>
    <message>
        <source>--tls and --tls-fingerprint go together (the certificate is pinned)</source>
        <translation>--tls und --tls-fingerprint gehören zusammen (das Zertifikat wird hinterlegt)</translation>
    </message>
    <message>
        <source>--tls-fingerprint &apos;%1&apos;: expected 64 hex digits (pairs may be separated by &apos;:&apos;)</source>
        <translation>--tls-fingerprint &apos;%1&apos;: 64 Hexadezimalziffern erwartet (Paare dürfen durch &apos;:&apos; getrennt sein)</translation>
    </message>
    <message>
        <source>With --report: the site named in the PDF&apos;s title block.</source>
        <translation>Mit --report: der Einsatzort im Titelblock des PDF.</translation>
    </message>
    <message>
        <source>With --report: the operator named in the PDF&apos;s title block.</source>
        <translation>Mit --report: der Bediener im Titelblock des PDF.</translation>
    </message>
    <message>
        <source>--site and --operator are only used with --report</source>
        <translation>--site und --operator gelten nur mit --report</translation>
    </message>
</context>
</TS>
