<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>Disconnected</source>
        <translation>Déconnecté</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <source>Authenticating</source>
        <translation>Authentification</translation>
    </message>
    <message>
        <source>Connected</source>
        <translation>Connecté</translation>
    </message>
    <message>
        <source>Reconnecting</source>
        <translation>Reconnexion</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Échec</translation>
    </message>
</context>
<context>
    <name>StickShaping</name>
    <message>
        <source>deadzone %1 is outside 0..0.5</source>
        <translation>zone morte %1 hors de 0..0,5</translation>
    </message>
    <message>
        <source>expo %1 is outside 0..1</source>
        <translation>expo %1 hors de 0..1</translation>
    </message>
</context>
<context>
    <name>kestrel::station::CommandSender</name>
    <message>
        <source>not connected</source>
        <translation>non connecté</translation>
    </message>
</context>
<context>
    <name>kestrel::station::CompareWindow</name>
    <message>
        <source>The comparison failed: %1</source>
        <translation>La comparaison a échoué : %1</translation>
    </message>
    <message>
        <source>Comparison cancelled; nothing changed.</source>
        <translation>Comparaison annulée ; rien n’a changé.</translation>
    </message>
    <message>
        <source>Kestrel inspector — compare inspections</source>
        <translation>Inspecteur Kestrel — comparer des inspections</translation>
    </message>
    <message>
        <source>Reference (A):</source>
        <translation>Référence (A) :</translation>
    </message>
    <message>
        <source>New (B):</source>
        <translation>Nouveau (B) :</translation>
    </message>
    <message>
        <source>Initial alignment:</source>
        <translation>Alignement initial :</translation>
    </message>
    <message>
        <source>Shift B by x, y, z:</source>
        <translation>Décaler B de x, y, z :</translation>
    </message>
    <message>
        <source>Turn B about z by:</source>
        <translation>Tourner B autour de z de :</translation>
    </message>
    <message>
        <source>Change threshold:</source>
        <translation>Seuil de changement :</translation>
    </message>
    <message>
        <source>Alignment (B onto A):</source>
        <translation>Alignement (B sur A) :</translation>
    </message>
    <message>
        <source>Changes:</source>
        <translation>Changements :</translation>
    </message>
    <message>
        <source>Manual: in the view, the arrow keys shift B along the screen, Page Up / Down raise or lower it, [ and ] turn it (Shift: ×10).</source>
        <translation>Manuel : dans la vue, les flèches déplacent B le long de l’écran, Page préc. / suiv. le montent ou le descendent, [ et ] le tournent (Maj : ×10).</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatique</translation>
    </message>
    <message>
        <source>Manual (then ICP)</source>
        <translation>Manuel (puis ICP)</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Lancer</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Export differences…</source>
        <translation>Exporter les différences…</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Points</translation>
    </message>
    <message>
        <source>Centre x (m)</source>
        <translation>Centre x (m)</translation>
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
        <translation>Taille x (m)</translation>
    </message>
    <message>
        <source>Moved</source>
        <translation>Déplacé</translation>
    </message>
    <message>
        <source>translation (%1, %2, %3) m, yaw %4°; ICP fitness %5 m² (RMS %6 cm)%7</source>
        <translation>translation (%1, %2, %3) m, lacet %4° ; qualité ICP %5 m² (RMS %6 cm)%7</translation>
    </message>
    <message>
        <source> — ICP did not converge</source>
        <translation> — l’ICP n’a pas convergé</translation>
    </message>
    <message>
        <source>appeared</source>
        <translation>apparu</translation>
    </message>
    <message>
        <source>disappeared</source>
        <translation>disparu</translation>
    </message>
    <message>
        <source>to #%1, %2 m</source>
        <translation>vers #%1, %2 m</translation>
    </message>
    <message>
        <source>from #%1</source>
        <translation>depuis #%1</translation>
    </message>
    <message>
        <source>not run yet</source>
        <translation>pas encore lancé</translation>
    </message>
    <message>
        <source>Reading the clouds</source>
        <translation>Lecture des nuages</translation>
    </message>
    <message>
        <source>Initial alignment</source>
        <translation>Alignement initial</translation>
    </message>
    <message>
        <source>ICP</source>
        <translation>ICP</translation>
    </message>
    <message>
        <source>Change detection</source>
        <translation>Détection des changements</translation>
    </message>
    <message>
        <source>Clustering</source>
        <translation>Regroupement</translation>
    </message>
    <message>
        <source>Writing the differences</source>
        <translation>Écriture des différences</translation>
    </message>
    <message>
        <source>Starting</source>
        <translation>Démarrage</translation>
    </message>
    <message>
        <source>Reference A: %1 points.</source>
        <translation>Référence A : %1 points.</translation>
    </message>
    <message>
        <source>New B: %1 points.</source>
        <translation>Nouveau B : %1 points.</translation>
    </message>
    <message>
        <source>Reference cloud (A)</source>
        <translation>Nuage de référence (A)</translation>
    </message>
    <message>
        <source>New cloud (B)</source>
        <translation>Nouveau nuage (B)</translation>
    </message>
    <message>
        <source>Compare inspections</source>
        <translation>Comparer des inspections</translation>
    </message>
    <message>
        <source>A comparison is already running.</source>
        <translation>Une comparaison est déjà en cours.</translation>
    </message>
    <message>
        <source>Load the reference cloud (A) and the new cloud (B) first.</source>
        <translation>Chargez d’abord le nuage de référence (A) et le nouveau nuage (B).</translation>
    </message>
    <message>
        <source>cannot create a temporary directory: %1</source>
        <translation>impossible de créer un dossier temporaire : %1</translation>
    </message>
    <message>
        <source>Comparing…</source>
        <translation>Comparaison…</translation>
    </message>
    <message>
        <source>The comparison&apos;s result cannot be read: %1</source>
        <translation>Le résultat de la comparaison est illisible : %1</translation>
    </message>
    <message>
        <source>The comparison&apos;s result cannot be read: its files hold %1 + %2 points, its summary %3 + %4</source>
        <translation>Le résultat de la comparaison est illisible : ses fichiers contiennent %1 + %2 points, son résumé %3 + %4</translation>
    </message>
    <message>
        <source>%1 change clusters, %2 of them a moved object; %3 points appeared, %4 disappeared (threshold %5 m).</source>
        <translation>%1 groupes de changements, dont %2 objet(s) déplacé(s) ; %3 points apparus, %4 disparus (seuil %5 m).</translation>
    </message>
    <message>
        <source>No comparison result to export yet.</source>
        <translation>Aucun résultat de comparaison à exporter pour l’instant.</translation>
    </message>
    <message>
        <source>%1: the differences are written as .ply or .pcd</source>
        <translation>%1 : les différences s’écrivent en .ply ou .pcd</translation>
    </message>
    <message>
        <source>Export differences</source>
        <translation>Exporter les différences</translation>
    </message>
    <message>
        <source>Labelled PLY (*.ply);;Labelled PCD (*.pcd)</source>
        <translation>PLY étiqueté (*.ply);;PCD étiqueté (*.pcd)</translation>
    </message>
    <message>
        <source>Exported %1 and %2.</source>
        <translation>%1 et %2 exportés.</translation>
    </message>
    <message>
        <source>Changes</source>
        <translation>Changements</translation>
    </message>
    <message>
        <source>unchanged (A and aligned B)</source>
        <translation>inchangé (A et B aligné)</translation>
    </message>
    <message>
        <source>appeared (in B only)</source>
        <translation>apparu (dans B seulement)</translation>
    </message>
    <message>
        <source>disappeared (in A only)</source>
        <translation>disparu (dans A seulement)</translation>
    </message>
    <message>
        <source>moved (both places)</source>
        <translation>déplacé (les deux emplacements)</translation>
    </message>
    <message>
        <source>selected cluster</source>
        <translation>cluster sélectionné</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Aperçu</translation>
    </message>
    <message>
        <source>reference A</source>
        <translation>référence A</translation>
    </message>
    <message>
        <source>new B, with the manual alignment applied (before the comparison)</source>
        <translation>nouveau B, avec l’alignement manuel appliqué (avant la comparaison)</translation>
    </message>
    <message>
        <source>#%1 moved to #%2</source>
        <translation>#%1 déplacé vers #%2</translation>
    </message>
    <message>
        <source>#%1 moved from #%2</source>
        <translation>#%1 déplacé depuis #%2</translation>
    </message>
    <message>
        <source>#%1 %2</source>
        <translation>#%1 %2</translation>
    </message>
    <message>
        <source>Loading reference A: %1…</source>
        <translation>Chargement de la référence A : %1…</translation>
    </message>
    <message>
        <source>Loading new B: %1…</source>
        <translation>Chargement du nouveau B : %1…</translation>
    </message>
    <message>
        <source>A cloud is still loading: wait for it.</source>
        <translation>Un nuage est encore en cours de chargement : attendez-le.</translation>
    </message>
    <message>
        <source>Clouds and flight logs (*.ply *.pcd *.xyz *.csv *.kbb)</source>
        <translation>Nuages et journaux de vol (*.ply *.pcd *.xyz *.csv *.kbb)</translation>
    </message>
    <message>
        <source>Compare two flight logs or two clouds: the check of what each flight saw needs both flights&apos; beams.</source>
        <translation>Comparez deux journaux de vol ou deux nuages : vérifier ce que chaque vol a vu demande les faisceaux des deux vols.</translation>
    </message>
    <message>
        <source>The comparison&apos;s result cannot be read: it says %1 points were seen by one flight only, its file holds %2</source>
        <translation>Le résultat de la comparaison est illisible : il annonce %1 points vus par un seul vol, son fichier en contient %2</translation>
    </message>
    <message>
        <source>%1 clusters (%2 points) seen by one flight only: not observed by the other, no change.</source>
        <translation>%1 groupes (%2 points) vus par un seul vol : non observés par l&apos;autre, aucun changement.</translation>
    </message>
    <message>
        <source>not observed</source>
        <translation>non observé</translation>
    </message>
    <message>
        <source>not observed (the other flight never looked there)</source>
        <translation>non observé (l&apos;autre vol n&apos;a jamais regardé là)</translation>
    </message>
</context>
<context>
    <name>kestrel::station::DeviceFeed</name>
    <message>
        <source>the vehicle refused STATUS (%1: %2); not asked again until the next connection</source>
        <translation>le véhicule a refusé STATUS (%1 : %2) ; plus demandé avant la prochaine connexion</translation>
    </message>
</context>
<context>
    <name>kestrel::station::DoseSourcesOverlay</name>
    <message>
        <source>%1 ± %2 µSv/h at 1 m</source>
        <translation>%1 ± %2 µSv/h à 1 m</translation>
    </message>
    <message>
        <source>%1 µSv/h at 1 m</source>
        <translation>%1 µSv/h à 1 m</translation>
    </message>
    <message>
        <source>source %1
%2</source>
        <translation>source %1
%2</translation>
    </message>
    <message>
        <source>Radiation sources: locating…</source>
        <translation>Sources de rayonnement : localisation…</translation>
    </message>
    <message>
        <source>Radiation sources: not estimated (%1)</source>
        <translation>Sources de rayonnement : non estimées (%1)</translation>
    </message>
    <message>
        <source>Radiation sources: not estimated (the tool&apos;s output: %1)</source>
        <translation>Sources de rayonnement : non estimées (sortie de l&apos;outil : %1)</translation>
    </message>
    <message>
        <source>Radiation sources: none (the readings are the background, %1 µSv/h)</source>
        <translation>Sources de rayonnement : aucune (les mesures sont le bruit de fond, %1 µSv/h)</translation>
    </message>
    <message numerus="yes">
        <source>Radiation sources: %n found (model chosen by %1)</source>
        <translation>
            <numerusform>Sources de rayonnement : %n trouvée (modèle choisi par %1)</numerusform>
            <numerusform>Sources de rayonnement : %n trouvées (modèle choisi par %1)</numerusform>
        </translation>
    </message>
    <message>
        <source>(updating…)</source>
        <translation>(mise à jour…)</translation>
    </message>
</context>
<context>
    <name>kestrel::station::FlightLogMenu</name>
    <message>
        <source>&amp;Flight logs</source>
        <translation>&amp;Journaux de vol</translation>
    </message>
    <message>
        <source>Mission &amp;report from a log…</source>
        <translation>&amp;Rapport de mission d’un journal…</translation>
    </message>
    <message>
        <source>Figures, PDF and the Table 7.1 summary of a black-box log (.kbb)</source>
        <translation>Figures, PDF et le résumé du tableau 7.1 d’un journal de la boîte noire (.kbb)</translation>
    </message>
    <message>
        <source>mission report: %1</source>
        <translation>rapport de mission : %1</translation>
    </message>
    <message>
        <source>mission report of %1 written to %2 (flight %3 s, RMSE from target %4 m)</source>
        <translation>rapport de mission de %1 écrit dans %2 (vol %3 s, RMSE par rapport à la cible %4 m)</translation>
    </message>
    <message>
        <source>Open a flight log</source>
        <translation>Ouvrir un journal de vol</translation>
    </message>
    <message>
        <source>Kestrel flight logs (*.kbb)</source>
        <translation>Journaux de vol Kestrel (*.kbb)</translation>
    </message>
    <message>
        <source>Folder for the report</source>
        <translation>Dossier du rapport</translation>
    </message>
    <message>
        <source>Mission report</source>
        <translation>Rapport de mission</translation>
    </message>
    <message>
        <source>The report is in %1. Open the folder?</source>
        <translation>Le rapport est dans %1. Ouvrir le dossier ?</translation>
    </message>
    <message>
        <source>flight log downloaded and verified: %1</source>
        <translation>journal de vol téléchargé et vérifié : %1</translation>
    </message>
    <message>
        <source>log download failed: %1</source>
        <translation>échec du téléchargement du journal : %1</translation>
    </message>
    <message>
        <source>log download: this window replays a log; there is no vehicle</source>
        <translation>téléchargement du journal : cette fenêtre rejoue un journal ; il n’y a pas de véhicule</translation>
    </message>
    <message>
        <source>Replay a flight log</source>
        <translation>Rejouer un journal de vol</translation>
    </message>
    <message>
        <source>replaying %1 in a new window</source>
        <translation>%1 est rejoué dans une nouvelle fenêtre</translation>
    </message>
    <message>
        <source>could not start the replay window</source>
        <translation>impossible de lancer la fenêtre de relecture</translation>
    </message>
    <message>
        <source>Re&amp;play a log…</source>
        <translation>Re&amp;jouer un journal…</translation>
    </message>
    <message>
        <source>Play a flight log through the station&apos;s window</source>
        <translation>Rejouer un journal de vol dans la fenêtre de la station</translation>
    </message>
    <message>
        <source>&amp;Download…</source>
        <translation>&amp;Télécharger…</translation>
    </message>
    <message>
        <source>Choose the vehicle&apos;s black-box logs to fetch over RLLC (the last flight&apos;s is preselected; resumable, verified by SHA-256)</source>
        <translation>Choisir les journaux de boîte noire du véhicule à récupérer par RLLC (celui du dernier vol est présélectionné ; reprise possible, vérifiés par SHA-256)</translation>
    </message>
    <message>
        <source>mission report: another report is still being written</source>
        <translation>rapport de mission : un autre rapport est encore en cours d&apos;écriture</translation>
    </message>
</context>
<context>
    <name>kestrel::station::Gamepad</name>
    <message>
        <source>game controller</source>
        <translation>manette de jeu</translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadHelpDialog</name>
    <message>
        <source>Gamepad layout</source>
        <translation>Disposition de la manette</translation>
    </message>
    <message>
        <source>Control</source>
        <translation>Commande</translation>
    </message>
    <message>
        <source>Function</source>
        <translation>Fonction</translation>
    </message>
    <message>
        <source>Velocity control: the sticks stream VEL at 25 Hz while deflected; centred, the vehicle holds (HOLD is sent once). Position control: the sticks are ignored. Unplugging the pad sends HOLD and raises a warning. Deadzone and expo: Settings → Gamepad.</source>
        <translation>Contrôle en vitesse : tant qu’un stick est dévié, VEL est envoyé à 25 Hz ; au centre, le véhicule se maintient (HOLD est envoyé une fois). Contrôle en position : les sticks sont ignorés. Débrancher la manette envoie HOLD et déclenche un avertissement. Zone morte et expo : Paramètres → Manette.</translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadLayoutPicture</name>
    <message>
        <source>Left stick</source>
        <translation>Stick gauche</translation>
    </message>
    <message>
        <source>forward/back, left/right (velocity)</source>
        <translation>avant/arrière, gauche/droite (vitesse)</translation>
    </message>
    <message>
        <source>Right stick</source>
        <translation>Stick droit</translation>
    </message>
    <message>
        <source>climb/descend, yaw left/right</source>
        <translation>monter/descendre, lacet gauche/droite</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>take off</source>
        <translation>décoller</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>land</source>
        <translation>atterrir</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>maintenir la position</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>switch velocity/position control</source>
        <translation>basculer contrôle vitesse/position</translation>
    </message>
    <message>
        <source>D-pad ◀ ▶</source>
        <translation>Croix ◀ ▶</translation>
    </message>
    <message>
        <source>rotate 90° left/right</source>
        <translation>tourner de 90° à gauche/droite</translation>
    </message>
    <message>
        <source>D-pad ▲ ▼</source>
        <translation>Croix ▲ ▼</translation>
    </message>
    <message>
        <source>height ±0.25 m</source>
        <translation>hauteur ±0,25 m</translation>
    </message>
    <message>
        <source>LB + RB + Start (1 s)</source>
        <translation>LB + RB + Start (1 s)</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>ARRÊT D’URGENCE</translation>
    </message>
</context>
<context>
    <name>kestrel::station::GamepadSettingsDialog</name>
    <message>
        <source>Gamepad settings</source>
        <translation>Paramètres de la manette</translation>
    </message>
    <message>
        <source>Deflection (fraction of full travel) that still counts as centred</source>
        <translation>Déviation (fraction de la course totale) encore considérée comme centrée</translation>
    </message>
    <message>
        <source>0 = linear, 1 = cubic: finer control near the centre</source>
        <translation>0 = linéaire, 1 = cubique : contrôle plus fin près du centre</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Manette</translation>
    </message>
    <message>
        <source>Deadzone</source>
        <translation>Zone morte</translation>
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
        <translation>Ouvrir un nuage…</translation>
    </message>
    <message>
        <source>&amp;Open cloud…</source>
        <translation>&amp;Ouvrir un nuage…</translation>
    </message>
    <message>
        <source>%1: %2 points</source>
        <translation>%1 : %2 points</translation>
    </message>
    <message>
        <source>Open cloud</source>
        <translation>Ouvrir un nuage</translation>
    </message>
    <message>
        <source>Clouds (*.ply *.pcd *.csv *.xyz)</source>
        <translation>Nuages de points (*.ply *.pcd *.csv *.xyz)</translation>
    </message>
    <message>
        <source>Kestrel inspector — 3D map</source>
        <translation>Inspecteur Kestrel — carte 3D</translation>
    </message>
    <message>
        <source>&amp;Inspector</source>
        <translation>&amp;Inspecteur</translation>
    </message>
    <message>
        <source>&amp;3D view</source>
        <translation>Vue &amp;3D</translation>
    </message>
    <message>
        <source>&amp;Export map…</source>
        <translation>&amp;Exporter la carte…</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vue</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Côté</translation>
    </message>
    <message>
        <source>Perspective</source>
        <translation>Perspective</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Couleur</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Hauteur</translation>
    </message>
    <message>
        <source>Flat</source>
        <translation>Uniforme</translation>
    </message>
    <message>
        <source>Height range</source>
        <translation>Plage de hauteur</translation>
    </message>
    <message>
        <source>Point size</source>
        <translation>Taille des points</translation>
    </message>
    <message>
        <source>Depth shading</source>
        <translation>Ombrage de profondeur</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exporter…</translation>
    </message>
    <message>
        <source>Click a point to read its coordinates; Ctrl+click a second to measure. Drag: orbit; Shift+drag: pan; wheel: zoom.</source>
        <translation>Cliquez sur un point pour lire ses coordonnées ; Ctrl+clic sur un second pour mesurer. Glisser : orbite ; Maj+glisser : déplacer ; molette : zoom.</translation>
    </message>
    <message>
        <source>Point: x %1 m, y %2 m, z %3 m</source>
        <translation>Point : x %1 m, y %2 m, z %3 m</translation>
    </message>
    <message>
        <source>Distance %1 m (horizontal %2 m, vertical %3 m)</source>
        <translation>Distance %1 m (horizontale %2 m, verticale %3 m)</translation>
    </message>
    <message>
        <source>%1: unknown format (use .ply, .pcd, .csv or .xyz)</source>
        <translation>%1 : format inconnu (utilisez .ply, .pcd, .csv ou .xyz)</translation>
    </message>
    <message>
        <source>The map is empty: nothing to export.</source>
        <translation>La carte est vide : rien à exporter.</translation>
    </message>
    <message>
        <source>Export map</source>
        <translation>Exporter la carte</translation>
    </message>
    <message>
        <source>PLY (*.ply);;PCD (*.pcd);;XYZ CSV (*.csv *.xyz)</source>
        <translation>PLY (*.ply);;PCD (*.pcd);;CSV XYZ (*.csv *.xyz)</translation>
    </message>
    <message>
        <source>Post-processing cancelled.</source>
        <translation>Post-traitement annulé.</translation>
    </message>
    <message>
        <source>Dose rate</source>
        <translation>Débit de dose</translation>
    </message>
    <message>
        <source>Dose range</source>
        <translation>Plage de dose</translation>
    </message>
    <message>
        <source>Open flight log…</source>
        <translation>Ouvrir un journal de vol…</translation>
    </message>
    <message>
        <source>Post-process…</source>
        <translation>Post-traiter…</translation>
    </message>
    <message>
        <source>Open &amp;flight log…</source>
        <translation>Ouvrir un &amp;journal de vol…</translation>
    </message>
    <message>
        <source>&amp;Post-process the flight log…</source>
        <translation>&amp;Post-traiter le journal de vol…</translation>
    </message>
    <message>
        <source>Export &amp;opened cloud…</source>
        <translation>Exporter le nuage &amp;ouvert…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Post-processing: outlier removal and voxel grid…</source>
        <translation>Post-traitement : suppression des points aberrants et grille de voxels…</translation>
    </message>
    <message>
        <source>Post-processing: re-running SLAM over every sweep…</source>
        <translation>Post-traitement : SLAM relancé sur chaque balayage…</translation>
    </message>
    <message>
        <source>%1: %2 points re-projected from the recorded scans</source>
        <translation>%1 : %2 points reprojetés à partir des balayages enregistrés</translation>
    </message>
    <message>
        <source>%1: %2 points, post-processed</source>
        <translation>%1 : %2 points, post-traités</translation>
    </message>
    <message>
        <source>Dose rate recorded; hottest: %1</source>
        <translation>Débit de dose enregistré ; points les plus chauds : %1</translation>
    </message>
    <message>
        <source>No dose rate recorded in this flight.</source>
        <translation>Aucun débit de dose enregistré pendant ce vol.</translation>
    </message>
    <message>
        <source>No cloud is open: nothing to export.</source>
        <translation>Aucun nuage ouvert : rien à exporter.</translation>
    </message>
    <message>
        <source>Export opened cloud</source>
        <translation>Exporter le nuage ouvert</translation>
    </message>
    <message>
        <source>A post-processing job is running: cancel it first.</source>
        <translation>Un post-traitement est en cours : annulez-le d&apos;abord.</translation>
    </message>
    <message>
        <source>%1 µSv/h at (%2, %3, %4) m</source>
        <translation>%1 µSv/h en (%2, %3, %4) m</translation>
    </message>
    <message>
        <source>Open flight log</source>
        <translation>Ouvrir un journal de vol</translation>
    </message>
    <message>
        <source>Black-box logs (*.kbb)</source>
        <translation>Journaux de boîte noire (*.kbb)</translation>
    </message>
    <message>
        <source>Open a flight log first.</source>
        <translation>Ouvrez d&apos;abord un journal de vol.</translation>
    </message>
    <message>
        <source>A post-processing job is already running.</source>
        <translation>Un post-traitement est déjà en cours.</translation>
    </message>
    <message>
        <source>cannot create a temporary directory: %1</source>
        <translation>impossible de créer un dossier temporaire : %1</translation>
    </message>
    <message>
        <source>Post-process</source>
        <translation>Post-traiter</translation>
    </message>
    <message>
        <source>Post-processed: %1 points.</source>
        <translation>Post-traité : %1 points.</translation>
    </message>
    <message>
        <source>not measured within %1 m</source>
        <translation>non mesuré à moins de %1 m</translation>
    </message>
    <message>
        <source>&amp;Compare inspections…</source>
        <translation>&amp;Comparer des inspections…</translation>
    </message>
    <message>
        <source>Live dose rate: no samples on this link.</source>
        <translation>Débit de dose en direct : aucune mesure sur cette liaison.</translation>
    </message>
    <message>
        <source>Live dose rate: %1 samples; hottest %2 µSv/h at (%3, %4, %5) m</source>
        <translation>Débit de dose en direct : %1 mesures ; maximum %2 µSv/h en (%3, %4, %5) m</translation>
    </message>
    <message>
        <source>%1: %2 points.</source>
        <translation>%1 : %2 points.</translation>
    </message>
    <message>
        <source>Auto</source>
        <translation>Auto</translation>
    </message>
    <message>
        <source>Range the dose colours from 0 to the hottest rate measured, rounded up; untick to set the range by hand.</source>
        <translation>Étaler les couleurs de dose de 0 au débit le plus élevé mesuré, arrondi au-dessus ; décocher pour fixer la plage à la main.</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>Chargement de %1…</translation>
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
        <translation>Une estimation en direct est déjà en cours.</translation>
    </message>
    <message>
        <source>%1 dose readings so far: at least %2 are needed for an estimate.</source>
        <translation>%1 mesures de dose jusqu&apos;ici : il en faut au moins %2 pour une estimation.</translation>
    </message>
    <message>
        <source>cannot create a temporary directory: %1</source>
        <translation>impossible de créer un dossier temporaire : %1</translation>
    </message>
    <message numerus="yes">
        <source>Live, from %n dose readings: %1</source>
        <translation>
            <numerusform>En direct, d&apos;après %n mesure de dose : %1</numerusform>
            <numerusform>En direct, d&apos;après %n mesures de dose : %1</numerusform>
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
        <translation>Téléchargement de %1 : %2 sur %3</translation>
    </message>
    <message>
        <source>Downloaded and verified (SHA-256): %1</source>
        <translation>Téléchargé et vérifié (SHA-256) : %1</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Échec : %1</translation>
    </message>
    <message>
        <source>Download flight logs</source>
        <translation>Télécharger les journaux de vol</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Journal</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Début</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Taille</translation>
    </message>
    <message>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Flight</source>
        <translation>Vol</translation>
    </message>
    <message>
        <source>Folder to download into</source>
        <translation>Dossier de téléchargement</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Parcourir…</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>&amp;Actualiser</translation>
    </message>
    <message>
        <source>&amp;Download</source>
        <translation>&amp;Télécharger</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>&amp;Fermer</translation>
    </message>
    <message>
        <source>A log download is running.</source>
        <translation>Un téléchargement de journal est en cours.</translation>
    </message>
    <message>
        <source>Not connected to a vehicle.</source>
        <translation>Non connecté à un véhicule.</translation>
    </message>
    <message>
        <source>Asking the vehicle for its logs…</source>
        <translation>Demande de ses journaux au véhicule…</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>en enregistrement</translation>
    </message>
    <message>
        <source>done</source>
        <translation>terminé</translation>
    </message>
    <message numerus="yes">
        <source>%n log(s) on the vehicle. The most recent flight&apos;s log is checked.</source>
        <translation>
            <numerusform>%n journal sur le véhicule. Celui du dernier vol est coché.</numerusform>
            <numerusform>%n journaux sur le véhicule. Celui du dernier vol est coché.</numerusform>
        </translation>
    </message>
    <message>
        <source>The vehicle has no flight log.</source>
        <translation>Le véhicule n’a aucun journal de vol.</translation>
    </message>
    <message numerus="yes">
        <source>%n log(s) on the vehicle; none is known to hold a flight: check the ones to download.</source>
        <translation>
            <numerusform>%n journal sur le véhicule ; aucun n’est connu pour contenir un vol : cochez ceux à télécharger.</numerusform>
            <numerusform>%n journaux sur le véhicule ; aucun n’est connu pour contenir un vol : cochez ceux à télécharger.</numerusform>
        </translation>
    </message>
    <message>
        <source>Download the flight logs into</source>
        <translation>Télécharger les journaux de vol dans</translation>
    </message>
    <message>
        <source>Check at least one log to download.</source>
        <translation>Cochez au moins un journal à télécharger.</translation>
    </message>
    <message>
        <source>Choose a folder to download into.</source>
        <translation>Choisissez un dossier de téléchargement.</translation>
    </message>
    <message numerus="yes">
        <source>Downloading %n log(s)…</source>
        <translation>
            <numerusform>Téléchargement de %n journal…</numerusform>
            <numerusform>Téléchargement de %n journaux…</numerusform>
        </translation>
    </message>
    <message>
        <source>not known</source>
        <translation>inconnu</translation>
    </message>
    <message>
        <source>%1 so far</source>
        <translation>%1 jusqu’ici</translation>
    </message>
    <message>
        <source>not known (the vehicle does not say)</source>
        <translation>inconnu (le véhicule ne le dit pas)</translation>
    </message>
    <message>
        <source>no flight (on the ground only)</source>
        <translation>pas de vol (au sol seulement)</translation>
    </message>
    <message>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <source>in flight now: take-off at %1, %2 airborne so far</source>
        <translation>en vol : décollage à %1, %2 en l’air jusqu’ici</translation>
    </message>
    <message>
        <source>flight: take-off at %1, %2 airborne</source>
        <translation>vol : décollage à %1, %2 en l’air</translation>
    </message>
    <message numerus="yes">
        <source> (%n take-offs)</source>
        <translation>
            <numerusform> (%n décollage)</numerusform>
            <numerusform> (%n décollages)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kestrel::station::LogDownload</name>
    <message>
        <source>cannot create the folder %1</source>
        <translation>impossible de créer le dossier %1</translation>
    </message>
    <message>
        <source>the link is not connected</source>
        <translation>la liaison n&apos;est pas établie</translation>
    </message>
    <message>
        <source>the link was lost; start again to resume</source>
        <translation>la liaison a été perdue ; relancer pour reprendre</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <source>unexpected LOGDATA line for %1 at %2</source>
        <translation>ligne LOGDATA inattendue pour %1 à %2</translation>
    </message>
    <message>
        <source>LOGDATA with bad base64 for %1</source>
        <translation>LOGDATA avec un base64 invalide pour %1</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>impossible d&apos;écrire %1 : %2</translation>
    </message>
    <message>
        <source>the daemon refused: %1</source>
        <translation>le démon refuse : %1</translation>
    </message>
    <message>
        <source>unexpected reply: %1</source>
        <translation>réponse inattendue : %1</translation>
    </message>
    <message>
        <source>the daemon has no black-box log</source>
        <translation>le démon n&apos;a aucun journal de la boîte noire</translation>
    </message>
    <message>
        <source>cannot read back %1</source>
        <translation>impossible de relire %1</translation>
    </message>
    <message>
        <source>%1: checksum mismatch (SHA-256 of the local copy differs from the daemon&apos;s); the local copy was removed, start again</source>
        <translation>%1 : somme de contrôle différente (le SHA-256 de la copie locale diffère de celui du démon) ; la copie locale a été supprimée, relancer</translation>
    </message>
    <message>
        <source>%1 can no longer be fetched from the vehicle (deleted since it was listed?): %2</source>
        <translation>%1 ne peut plus être récupéré du véhicule (supprimé depuis la liste ?) : %2</translation>
    </message>
    <message>
        <source>no log on the vehicle is known to hold a flight; choose one by name</source>
        <translation>aucun journal du véhicule n’est connu pour contenir un vol ; choisissez-en un par son nom</translation>
    </message>
    <message>
        <source>the vehicle no longer lists the log %1 (deleted since it was listed?)</source>
        <translation>le véhicule ne liste plus le journal %1 (supprimé depuis la liste ?)</translation>
    </message>
    <message>
        <source>the vehicle lists only one of the two files of the log %1</source>
        <translation>le véhicule ne liste qu’un des deux fichiers du journal %1</translation>
    </message>
</context>
<context>
    <name>kestrel::station::MainWindow</name>
    <message>
        <source>%1: no reply (the connection ended)</source>
        <translation>%1 : pas de réponse (la connexion s’est terminée)</translation>
    </message>
    <message>
        <source>game controllers unavailable: %1</source>
        <translation>manettes indisponibles : %1</translation>
    </message>
    <message>
        <source>%1 connected</source>
        <translation>%1 connectée</translation>
    </message>
    <message>
        <source>%1 disconnected: HOLD sent, the vehicle holds its position</source>
        <translation>%1 déconnectée : HOLD envoyé, le véhicule maintient sa position</translation>
    </message>
    <message>
        <source>About Kestrel station</source>
        <translation>À propos de la station Kestrel</translation>
    </message>
    <message>
        <source>Kestrel ground station %1: talks RLLC to kestrel-onboard.</source>
        <translation>Station sol Kestrel %1 : dialogue en RLLC avec kestrel-onboard.</translation>
    </message>
    <message>
        <source>&amp;Connection</source>
        <translation>&amp;Connexion</translation>
    </message>
    <message>
        <source>&amp;Connect…</source>
        <translation>Se &amp;connecter…</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>Se &amp;déconnecter</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Vehicle</source>
        <translation>&amp;Véhicule</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Paramètres</translation>
    </message>
    <message>
        <source>&amp;Gamepad…</source>
        <translation>&amp;Manette…</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts…</source>
        <translation>&amp;Raccourcis clavier…</translation>
    </message>
    <message>
        <source>&amp;Gamepad layout…</source>
        <translation>&amp;Disposition de la manette…</translation>
    </message>
    <message>
        <source>&amp;About…</source>
        <translation>À &amp;propos…</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message numerus="yes">
        <source>%1 refused (%2): %3 — %n time(s) more</source>
        <translation>
            <numerusform>%1 refusé (%2) : %3 — %n fois de plus</numerusform>
            <numerusform>%1 refusé (%2) : %3 — %n fois de plus</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 refused (%2): %3</source>
        <translation>%1 refusé (%2) : %3</translation>
    </message>
    <message>
        <source>%1 not sent: %2</source>
        <translation>%1 non envoyé : %2</translation>
    </message>
    <message>
        <source>Kestrel station — %1</source>
        <translation>Station Kestrel — %1</translation>
    </message>
    <message>
        <source>Kestrel station — not connected</source>
        <translation>Station Kestrel — non connectée</translation>
    </message>
    <message>
        <source>none connected</source>
        <translation>aucune branchée</translation>
    </message>
    <message>
        <source>unavailable</source>
        <translation>indisponible</translation>
    </message>
    <message>
        <source>Connect to kestrel-onboard</source>
        <translation>Se connecter à kestrel-onboard</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>RLLC key file</source>
        <translation>Fichier de clé RLLC</translation>
    </message>
    <message>
        <source>Address (host:port)</source>
        <translation>Adresse (hôte:port)</translation>
    </message>
    <message>
        <source>Key file</source>
        <translation>Fichier de clé</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <source>emergency stop chord held: sending ESTOP CONFIRM</source>
        <translation>combinaison d’arrêt d’urgence maintenue : envoi de ESTOP CONFIRM</translation>
    </message>
    <message>
        <source>Take-off height %1 m: press Take off</source>
        <translation>Hauteur de décollage %1 m : appuyez sur « Décoller »</translation>
    </message>
    <message>
        <source>TLS (kestrel-onboard --tls)</source>
        <translation>TLS (kestrel-onboard --tls)</translation>
    </message>
    <message>
        <source>SHA-256 from the daemon&apos;s log: AB:CD:…</source>
        <translation>SHA-256 du journal du démon : AB:CD:…</translation>
    </message>
    <message>
        <source>Certificate fingerprint</source>
        <translation>Empreinte du certificat</translation>
    </message>
    <message>
        <source>The certificate fingerprint must be 64 hex digits (pairs may be separated by &apos;:&apos;).</source>
        <translation>L&apos;empreinte du certificat doit comporter 64 chiffres hexadécimaux (les paires peuvent être séparées par &apos;:&apos;).</translation>
    </message>
    <message>
        <source>V&amp;iew</source>
        <translation>Affic&amp;hage</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Périphériques</translation>
    </message>
    <message>
        <source>Kestrel station — replay of %1</source>
        <translation>Station Kestrel — relecture de %1</translation>
    </message>
    <message>
        <source>Replay: nothing is sent to a vehicle</source>
        <translation>Relecture : rien n’est envoyé à un véhicule</translation>
    </message>
</context>
<context>
    <name>kestrel::station::PilotSeatControls</name>
    <message>
        <source>connected as observer: the vehicle obeys only the pilot. To fly, take the pilot seat (Vehicle menu).</source>
        <translation>connecté en observateur : le véhicule n’obéit qu’au pilote. Pour voler, prenez le siège du pilote (menu Véhicule).</translation>
    </message>
    <message>
        <source>you are the pilot now</source>
        <translation>vous êtes maintenant le pilote</translation>
    </message>
    <message>
        <source>you are an observer now: the pilot seat went to another station</source>
        <translation>vous êtes maintenant observateur : le siège du pilote est passé à une autre station</translation>
    </message>
    <message>
        <source>the pilot seat is free: the vehicle has no pilot</source>
        <translation>le siège du pilote est libre : le véhicule n’a pas de pilote</translation>
    </message>
    <message>
        <source>station %1 asks for the pilot seat (Vehicle ▸ Hand over the pilot seat)</source>
        <translation>la station %1 demande le siège du pilote (Véhicule ▸ Céder le siège du pilote)</translation>
    </message>
    <message>
        <source>Take the pilot seat</source>
        <translation>Prendre le siège du pilote</translation>
    </message>
    <message>
        <source>PILOT claim: fly the vehicle (only while nobody else is pilot)</source>
        <translation>PILOT claim : piloter le véhicule (seulement si personne d’autre n’est pilote)</translation>
    </message>
    <message>
        <source>Ask the pilot for the seat</source>
        <translation>Demander le siège au pilote</translation>
    </message>
    <message>
        <source>PILOT request: the pilot may hand the seat over</source>
        <translation>PILOT request : le pilote peut céder le siège</translation>
    </message>
    <message>
        <source>Hand over the pilot seat</source>
        <translation>Céder le siège du pilote</translation>
    </message>
    <message>
        <source>PILOT grant: give the seat to the station that asked for it</source>
        <translation>PILOT grant : donner le siège à la station qui l’a demandé</translation>
    </message>
    <message>
        <source>Give up the pilot seat</source>
        <translation>Quitter le siège du pilote</translation>
    </message>
    <message>
        <source>PILOT release: the vehicle has no pilot and follows its link-loss rules</source>
        <translation>PILOT release : le véhicule n’a plus de pilote et suit ses règles de perte de liaison</translation>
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
        <translation>Relecture</translation>
    </message>
    <message>
        <source>Play / pause</source>
        <translation>Lecture / pause</translation>
    </message>
    <message>
        <source>Play or pause the replay (Space)</source>
        <translation>Lancer ou mettre en pause la relecture (Espace)</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Pas</translation>
    </message>
    <message>
        <source>Feed the next recorded line and pause</source>
        <translation>Injecter la ligne enregistrée suivante et faire une pause</translation>
    </message>
    <message>
        <source>Next message</source>
        <translation>Message suivant</translation>
    </message>
    <message>
        <source>Jump to the next message of the flight</source>
        <translation>Aller au message suivant du vol</translation>
    </message>
    <message>
        <source>Replay speed (0.1–10 × the flight&apos;s time)</source>
        <translation>Vitesse de relecture (0,1–10 × le temps du vol)</translation>
    </message>
    <message>
        <source>Position in the flight: drag to seek</source>
        <translation>Position dans le vol : faire glisser pour se déplacer</translation>
    </message>
</context>
<context>
    <name>kestrel::station::ReplayLink</name>
    <message>
        <source>the log holds no session %1</source>
        <translation>le journal ne contient pas de session %1</translation>
    </message>
    <message>
        <source>malformed line in the log: %1</source>
        <translation>ligne mal formée dans le journal : %1</translation>
    </message>
    <message>
        <source>bad %1 in the log: %2</source>
        <translation>%1 invalide dans le journal : %2</translation>
    </message>
    <message>
        <source>the log holds neither an RLLC session nor flight data to replay</source>
        <translation>le journal ne contient ni session RLLC ni données de vol à rejouer</translation>
    </message>
</context>
<context>
    <name>kestrel::station::RoutePlannerFeed</name>
    <message>
        <source>Only the pilot can fly a route: take the pilot seat first (Vehicle menu)</source>
        <translation>Seul le pilote peut lancer une route : prenez d’abord le siège du pilote (menu Véhicule)</translation>
    </message>
    <message>
        <source>This vehicle does not plan routes around obstacles (an older kestrel-onboard): map clicks fly the straight line (GOTO)</source>
        <translation>Ce véhicule ne planifie pas de routes autour des obstacles (un kestrel-onboard plus ancien) : un clic sur la carte fait voler en ligne droite (GOTO)</translation>
    </message>
</context>
<context>
    <name>kestrel::station::ShortcutsDialog</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Commande</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Touche</translation>
    </message>
    <message>
        <source>Letter keys act when the RLLC command line does not have the focus. The emergency stop needs two presses of F12 within 3 s.</source>
        <translation>Les touches lettres agissent lorsque la ligne de commande RLLC n’a pas le focus. L’arrêt d’urgence demande deux appuis sur F12 en moins de 3 s.</translation>
    </message>
</context>
<context>
    <name>kestrel::station::SimProcess</name>
    <message>
        <source>kestrel-onboard did not report &apos;listening&apos; within %1 s</source>
        <translation>kestrel-onboard n’a pas annoncé « listening » en %1 s</translation>
    </message>
    <message>
        <source>cannot start %1: %2</source>
        <translation>impossible de lancer %1 : %2</translation>
    </message>
    <message>
        <source>no kestrel-onboard executable at %1 (use --onboard PATH)</source>
        <translation>aucun exécutable kestrel-onboard à %1 (utilisez --onboard CHEMIN)</translation>
    </message>
    <message>
        <source>cannot create a temporary directory for the key: %1</source>
        <translation>impossible de créer un répertoire temporaire pour la clé : %1</translation>
    </message>
    <message>
        <source>cannot write the key file: %1</source>
        <translation>impossible d’écrire le fichier de clé : %1</translation>
    </message>
    <message>
        <source>kestrel-onboard announced an unusable address: &apos;%1&apos;</source>
        <translation>kestrel-onboard a annoncé une adresse inutilisable : « %1 »</translation>
    </message>
    <message>
        <source>kestrel-onboard crashed</source>
        <translation>kestrel-onboard a planté</translation>
    </message>
    <message>
        <source>kestrel-onboard exited with code %1</source>
        <translation>kestrel-onboard s’est terminé avec le code %1</translation>
    </message>
    <message>
        <source>%1; its stderr ends with:
%2</source>
        <translation>%1 ; sa sortie d’erreur se termine par :
%2</translation>
    </message>
</context>
<context>
    <name>kestrel::station::SmokeTest</name>
    <message>
        <source>no TEL within %1 s (link: %2)</source>
        <translation>aucun TEL en %1 s (liaison : %2)</translation>
    </message>
    <message>
        <source>smoke-test: ok (first TEL after %1 ms)</source>
        <translation>smoke-test : ok (premier TEL après %1 ms)</translation>
    </message>
    <message>
        <source>login refused: %1</source>
        <translation>connexion refusée : %1</translation>
    </message>
    <message>
        <source>smoke-test: failed: %1</source>
        <translation>smoke-test : échec : %1</translation>
    </message>
</context>
<context>
    <name>kestrel::station::Station</name>
    <message>
        <source>kestrel-onboard listens on %1:%2</source>
        <translation>kestrel-onboard écoute sur %1:%2</translation>
    </message>
    <message>
        <source>simulator: %1</source>
        <translation>simulateur : %1</translation>
    </message>
    <message>
        <source>starting %1 --sim %2</source>
        <translation>lancement de %1 --sim %2</translation>
    </message>
</context>
<context>
    <name>kestrel::station::StationControls</name>
    <message numerus="yes">
        <source>Emergency stop armed: press again within %n s to stop the motors</source>
        <translation>
            <numerusform>Arrêt d’urgence armé : appuyez de nouveau dans les %n seconde pour couper les moteurs</numerusform>
            <numerusform>Arrêt d’urgence armé : appuyez de nouveau dans les %n secondes pour couper les moteurs</numerusform>
        </translation>
    </message>
    <message>
        <source>Emergency stop disarmed (not confirmed in time)</source>
        <translation>Arrêt d’urgence désarmé (pas confirmé à temps)</translation>
    </message>
    <message>
        <source>Take off</source>
        <translation>Décoller</translation>
    </message>
    <message>
        <source>Land</source>
        <translation>Atterrir</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Maintenir</translation>
    </message>
    <message>
        <source>Rotate left 90°</source>
        <translation>Tourner de 90° à gauche</translation>
    </message>
    <message>
        <source>Rotate right 90°</source>
        <translation>Tourner de 90° à droite</translation>
    </message>
    <message>
        <source>Height +0.25 m</source>
        <translation>Hauteur +0,25 m</translation>
    </message>
    <message>
        <source>Height −0.25 m</source>
        <translation>Hauteur −0,25 m</translation>
    </message>
    <message>
        <source>Velocity control</source>
        <translation>Contrôle en vitesse</translation>
    </message>
    <message>
        <source>CONFIRM emergency stop</source>
        <translation>CONFIRMER l’arrêt d’urgence</translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>Arrêt d’urgence</translation>
    </message>
    <message>
        <source>Take off to the height slider&apos;s target (1.0 m if none)</source>
        <translation>Décoller à la hauteur cible du curseur de hauteur (1,0 m à défaut)</translation>
    </message>
    <message>
        <source>Descend and land where the vehicle is</source>
        <translation>Descendre et atterrir à l’endroit où se trouve le véhicule</translation>
    </message>
    <message>
        <source>Stop and hold the current position</source>
        <translation>S’arrêter et maintenir la position actuelle</translation>
    </message>
    <message>
        <source>Turn 90° anticlockwise</source>
        <translation>Tourner de 90° dans le sens antihoraire</translation>
    </message>
    <message>
        <source>Turn 90° clockwise</source>
        <translation>Tourner de 90° dans le sens horaire</translation>
    </message>
    <message>
        <source>Raise the target by 0.25 m</source>
        <translation>Monter la cible de 0,25 m</translation>
    </message>
    <message>
        <source>Lower the target by 0.25 m</source>
        <translation>Descendre la cible de 0,25 m</translation>
    </message>
    <message>
        <source>On: the gamepad&apos;s sticks fly the vehicle by velocity. Off: position control, sticks ignored</source>
        <translation>Activé : les sticks de la manette pilotent le véhicule en vitesse. Désactivé : contrôle en position, sticks ignorés</translation>
    </message>
    <message>
        <source>Motors off now. Press twice within 3 s: the first press arms, the second confirms</source>
        <translation>Coupe les moteurs immédiatement. Appuyer deux fois en moins de 3 s : le premier appui arme, le second confirme</translation>
    </message>
    <message>
        <source>No telemetry yet: the current target height is unknown</source>
        <translation>Pas encore de télémesure : la hauteur cible actuelle est inconnue</translation>
    </message>
    <message>
        <source>No telemetry yet: the target height cannot be set</source>
        <translation>Pas encore de télémesure : la hauteur cible ne peut pas être réglée</translation>
    </message>
</context>
<context>
    <name>kestrel::station::TcpLink</name>
    <message>
        <source>no login within %1 ms</source>
        <translation>pas de connexion en %1 ms</translation>
    </message>
    <message>
        <source>a line from the server was longer than %1 bytes and was dropped</source>
        <translation>une ligne du serveur dépassait %1 octets et a été rejetée</translation>
    </message>
    <message>
        <source>malformed line from the server during login: %1</source>
        <translation>ligne mal formée du serveur pendant la connexion : %1</translation>
    </message>
    <message>
        <source>malformed line from the server: %1</source>
        <translation>ligne mal formée du serveur : %1</translation>
    </message>
    <message>
        <source>connection lost</source>
        <translation>connexion perdue</translation>
    </message>
    <message>
        <source>the server closed the connection during login</source>
        <translation>le serveur a fermé la connexion pendant l’authentification</translation>
    </message>
    <message>
        <source>bad ROLE: the first field must be pilot or observer</source>
        <translation>ROLE invalide : le premier champ doit être pilot ou observer</translation>
    </message>
    <message>
        <source>connecting to %1 in plain text: anyone on the network path can read the telemetry and inject commands; use TLS (kestrel-onboard --tls) or a tunnel</source>
        <translation>connexion à %1 en clair : toute personne sur le chemin réseau peut lire la télémétrie et injecter des commandes ; utilisez TLS (kestrel-onboard --tls) ou un tunnel</translation>
    </message>
    <message>
        <source>TLS: no certificate fingerprint is pinned for %1; the daemon presented %2. Compare it with the daemon&apos;s log line &quot;TLS certificate SHA-256 fingerprint&quot; and pin it to connect</source>
        <translation>TLS : aucune empreinte de certificat n&apos;est épinglée pour %1 ; le démon a présenté %2. Comparez-la avec la ligne &quot;TLS certificate SHA-256 fingerprint&quot; du journal du démon et épinglez-la pour vous connecter</translation>
    </message>
    <message>
        <source>TLS: the certificate of %1 is not the pinned one (presented %2, pinned %3); the key was not sent. Someone may be intercepting the link; if the daemon&apos;s certificate was replaced, pin the new fingerprint</source>
        <translation>TLS : le certificat de %1 n&apos;est pas celui épinglé (présenté %2, épinglé %3) ; la clé n&apos;a pas été envoyée. Quelqu&apos;un intercepte peut-être la liaison ; si le certificat du démon a été remplacé, épinglez la nouvelle empreinte</translation>
    </message>
    <message>
        <source>TLS: %1</source>
        <translation>TLS : %1</translation>
    </message>
    <message>
        <source>bad %1: %2</source>
        <translation>%1 invalide : %2</translation>
    </message>
</context>
<context>
    <name>kestrel::station::TelemetryPanel</name>
    <message>
        <source>Time [s]</source>
        <translation>Temps [s]</translation>
    </message>
    <message>
        <source>Position x y z [m]</source>
        <translation>Position x y z [m]</translation>
    </message>
    <message>
        <source>Roll pitch yaw [°]</source>
        <translation>Roulis tangage lacet [°]</translation>
    </message>
    <message>
        <source>Target x y z [m]</source>
        <translation>Cible x y z [m]</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <source>Battery [%]</source>
        <translation>Batterie [%]</translation>
    </message>
    <message>
        <source>TEL rate [Hz]</source>
        <translation>Cadence TEL [Hz]</translation>
    </message>
</context>
<context>
    <name>kestrel::station::ToolJob</name>
    <message>
        <source>cannot start %1: %2</source>
        <translation>impossible de démarrer %1 : %2</translation>
    </message>
    <message>
        <source>another job is still running</source>
        <translation>une autre tâche est encore en cours</translation>
    </message>
    <message>
        <source>no kestrel-tool executable at %1</source>
        <translation>aucun exécutable kestrel-tool à %1</translation>
    </message>
    <message>
        <source>%1 crashed%2</source>
        <translation>%1 a planté%2</translation>
    </message>
    <message>
        <source>%1 exited with code %2%3</source>
        <translation>%1 s&apos;est terminé avec le code %2%3</translation>
    </message>
</context>
<context>
    <name>kestrel::station::Translations</name>
    <message>
        <source>unknown language &apos;%1&apos; (available: %2)</source>
        <translation>langue inconnue « %1 » (disponibles : %2)</translation>
    </message>
    <message>
        <source>the translation %1 is missing</source>
        <translation>la traduction %1 est absente</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::ArtificialHorizon</name>
    <message>
        <source>Artificial horizon: roll, pitch and heading</source>
        <translation>Horizon artificiel : roulis, tangage et cap</translation>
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
        <translation>Déconnecté</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Connexion…</translation>
    </message>
    <message>
        <source>Authenticating…</source>
        <translation>Authentification…</translation>
    </message>
    <message>
        <source>Connected as %1</source>
        <translation>Connecté en tant que %1</translation>
    </message>
    <message>
        <source>Connection lost</source>
        <translation>Connexion perdue</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Échec : %1</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message numerus="yes">
        <source>%1 — reconnecting in %n s</source>
        <translation>
            <numerusform>%1 — reconnexion dans %n s</numerusform>
            <numerusform>%1 — reconnexion dans %n s</numerusform>
        </translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Relecture</translation>
    </message>
    <message>
        <source>Replay: %1</source>
        <translation>Relecture : %1</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::DeviceTableModel</name>
    <message>
        <source>Sensor</source>
        <translation>Capteur</translation>
    </message>
    <message>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Driver</source>
        <translation>Pilote</translation>
    </message>
    <message>
        <source>Endpoint</source>
        <translation>Point d’accès</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modèle</translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation>Micrologiciel</translation>
    </message>
    <message>
        <source>Serial</source>
        <translation>N° de série</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Liaison</translation>
    </message>
    <message>
        <source>Rate (Hz)</source>
        <translation>Fréquence (Hz)</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Mesures</translation>
    </message>
    <message>
        <source>Errors</source>
        <translation>Erreurs</translation>
    </message>
    <message>
        <source>Last sample</source>
        <translation>Dernière mesure</translation>
    </message>
    <message>
        <source>Last error</source>
        <translation>Dernière erreur</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::DevicesView</name>
    <message numerus="yes">
        <source>%n device(s), updated every second while this panel is open</source>
        <translation>
            <numerusform>%n périphérique, mis à jour chaque seconde tant que ce panneau est ouvert</numerusform>
            <numerusform>%n périphériques, mis à jour chaque seconde tant que ce panneau est ouvert</numerusform>
        </translation>
    </message>
    <message>
        <source>Waiting for the vehicle&apos;s report…</source>
        <translation>En attente du rapport du véhicule…</translation>
    </message>
    <message>
        <source>No report for %1 s: the values shown are old</source>
        <translation>Aucun rapport depuis %1 s : les valeurs affichées sont anciennes</translation>
    </message>
    <message>
        <source>Not connected: the values shown are from the last connection</source>
        <translation>Non connecté : les valeurs affichées datent de la dernière connexion</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>Non connecté</translation>
    </message>
    <message>
        <source>No devices: this vehicle reports none. The simulator in process (kestrel-onboard --sim) has no device components.</source>
        <translation>Aucun périphérique : ce véhicule n’en signale aucun. Le simulateur intégré au processus (kestrel-onboard --sim) n’a pas de composants périphériques.</translation>
    </message>
    <message>
        <source>Actuator %1: %2</source>
        <translation>Actionneur %1 : %2</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(sans nom)</translation>
    </message>
    <message>
        <source>(no state)</source>
        <translation>(sans état)</translation>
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
        <translation>Nouvelle hauteur cible ; Entrée confirme, Échap annule</translation>
    </message>
    <message>
        <source>Set height</source>
        <translation>Régler la hauteur</translation>
    </message>
    <message>
        <source>Send the proposed target height</source>
        <translation>Envoyer la hauteur cible proposée</translation>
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
        <translation>Nord en haut</translation>
    </message>
    <message>
        <source>On: world +x points up. Off: the vehicle&apos;s heading points up.</source>
        <translation>Activé : le +x du monde pointe vers le haut. Désactivé : le cap du véhicule pointe vers le haut.</translation>
    </message>
    <message>
        <source>Disp. Trails</source>
        <translation>Aff. trace</translation>
    </message>
    <message>
        <source>Show the breadcrumb trail</source>
        <translation>Afficher la trace parcourue</translation>
    </message>
    <message>
        <source>Disp. Heading</source>
        <translation>Aff. cap</translation>
    </message>
    <message>
        <source>Show the heading line</source>
        <translation>Afficher la ligne de cap</translation>
    </message>
    <message>
        <source>Disp. Position</source>
        <translation>Aff. position</translation>
    </message>
    <message>
        <source>Show the vehicle&apos;s coordinates</source>
        <translation>Afficher les coordonnées du véhicule</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Suivre</translation>
    </message>
    <message>
        <source>Keep the vehicle in the centre</source>
        <translation>Garder le véhicule au centre</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Mesurer</translation>
    </message>
    <message>
        <source>Drag (or click twice) to measure a distance; Shift does the same in any mode</source>
        <translation>Glisser (ou cliquer deux fois) pour mesurer une distance ; Maj fait de même dans tous les modes</translation>
    </message>
    <message>
        <source>+</source>
        <translation>+</translation>
    </message>
    <message>
        <source>Zoom in</source>
        <translation>Zoom avant</translation>
    </message>
    <message>
        <source>−</source>
        <translation>−</translation>
    </message>
    <message>
        <source>Zoom out</source>
        <translation>Zoom arrière</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MapView</name>
    <message>
        <source>avoidance: stopped</source>
        <translation>évitement : arrêté</translation>
    </message>
    <message>
        <source>avoidance: centring</source>
        <translation>évitement : centrage</translation>
    </message>
    <message>
        <source>Go here? (x %1 m, y %2 m) — Enter/click again to confirm, Esc to cancel</source>
        <translation>Aller ici ? (x %1 m, y %2 m) — Entrée/cliquer à nouveau pour confirmer, Échap pour annuler</translation>
    </message>
    <message>
        <source>(%1, %2) m is outside the geofence x %3…%4 m, y %5…%6 m</source>
        <translation>(%1, %2) m est hors de la géobarrière x %3…%4 m, y %5…%6 m</translation>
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
        <translation>hauteur</translation>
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
        <translation>Heure</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Niveau</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Message</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::MessageLogView</name>
    <message>
        <source>General</source>
        <translation>Général</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avertissements</translation>
    </message>
    <message>
        <source>Errors</source>
        <translation>Erreurs</translation>
    </message>
    <message>
        <source>Fatals</source>
        <translation>Fatales</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>Sécurité</translation>
    </message>
    <message>
        <source>Server</source>
        <translation>Serveur</translation>
    </message>
    <message>
        <source>Broadcaster</source>
        <translation>Diffuseur</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Appareils</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Cible</translation>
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
        <translation>Avertissement</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Erreur</translation>
    </message>
    <message>
        <source>Fatal</source>
        <translation>Fatal</translation>
    </message>
    <message>
        <source>All sources</source>
        <translation>Toutes les sources</translation>
    </message>
    <message>
        <source>Show only this source</source>
        <translation>Afficher uniquement cette source</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Rechercher</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>Copier</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <extracomment>A message-log tab: its name and how many messages it holds.</extracomment>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Info %1 · Warning %2 · Error %3 · Fatal %4 — showing %5 of %6</source>
        <translation>Info %1 · Avertissement %2 · Erreur %3 · Fatal %4 — %5 sur %6 affichés</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::RllcConsole</name>
    <message>
        <source>Copy all</source>
        <translation>Tout copier</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Suivre</translation>
    </message>
    <message>
        <source>Keep the newest line in view</source>
        <translation>Garder la ligne la plus récente visible</translation>
    </message>
    <message>
        <source>Show TEL</source>
        <translation>Afficher TEL</translation>
    </message>
    <message>
        <source>Show the telemetry lines (25 Hz)</source>
        <translation>Afficher les lignes de télémesure (25 Hz)</translation>
    </message>
    <message>
        <source>RLLC command, e.g. PING</source>
        <translation>Commande RLLC, p. ex. PING</translation>
    </message>
    <message numerus="yes">
        <source>%n TEL line(s) hidden</source>
        <translation>
            <numerusform>%n ligne TEL masquée</numerusform>
            <numerusform>%n lignes TEL masquées</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::RouteConfirmBar</name>
    <message>
        <source>Route around obstacles: %1 legs, %2 m</source>
        <translation>Route autour des obstacles : %1 segments, %2 m</translation>
    </message>
    <message>
        <source>Straight route: %1 m</source>
        <translation>Route en ligne droite : %1 m</translation>
    </message>
    <message>
        <source>Fly route</source>
        <translation>Suivre la route</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Fly this route, leg by leg</source>
        <translation>Suivre cette route, segment par segment</translation>
    </message>
    <message>
        <source>Forget this route; the vehicle does not move</source>
        <translation>Oublier cette route ; le véhicule ne bouge pas</translation>
    </message>
</context>
<context>
    <name>kestrel::widgets::WarningLights</name>
    <message>
        <source>Click a light to show its messages and acknowledge it</source>
        <translation>Cliquer sur un voyant pour afficher ses messages et l’acquitter</translation>
    </message>
    <message>
        <source>Warning (%1)</source>
        <translation>Avertissement (%1)</translation>
    </message>
    <message>
        <source>Error (%1)</source>
        <translation>Erreur (%1)</translation>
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
        <translation>« %1 » n’est pas HÔTE:PORT</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no port in 1..65535</source>
        <translation>« %1 » n’a pas de port dans 1..65535</translation>
    </message>
    <message>
        <source>Kestrel ground station: talks RLLC to kestrel-onboard.</source>
        <translation>Station sol Kestrel : dialogue en RLLC avec kestrel-onboard.</translation>
    </message>
    <message>
        <source>Connect to a running kestrel-onboard.</source>
        <translation>Se connecter à un kestrel-onboard en cours d’exécution.</translation>
    </message>
    <message>
        <source>The RLLC key file (with --connect).</source>
        <translation>Le fichier de clé RLLC (avec --connect).</translation>
    </message>
    <message>
        <source>Start kestrel-onboard --sim as a child on a free loopback port with a fresh key and connect to it. Optional argument: the scenario (default arena), e.g. --sim=arena or --sim arena.</source>
        <translation>Lancer kestrel-onboard --sim comme processus enfant sur un port de bouclage libre avec une clé neuve et s’y connecter. Argument facultatif : le scénario (par défaut arena), p. ex. --sim=arena ou --sim arena.</translation>
    </message>
    <message>
        <source>The kestrel-onboard binary for --sim (default: next to this program).</source>
        <translation>L’exécutable kestrel-onboard pour --sim (par défaut : à côté de ce programme).</translation>
    </message>
    <message>
        <source>Connect, wait for the first TEL (20 s at most), print the result and exit: 0 on success, 1 with the reason.</source>
        <translation>Se connecter, attendre le premier TEL (20 s au plus), afficher le résultat et quitter : 0 en cas de succès, 1 avec la raison.</translation>
    </message>
    <message>
        <source>User interface language: en, de or fr (default: the last one chosen in the Language menu, else en).</source>
        <translation>Langue de l’interface : en, de ou fr (par défaut : la dernière choisie dans le menu Langue, sinon en).</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation>argument inattendu « %1 »</translation>
    </message>
    <message>
        <source>--lang: unknown language &apos;%1&apos; (available: en, de, fr)</source>
        <translation>--lang : langue inconnue « %1 » (disponibles : en, de, fr)</translation>
    </message>
    <message>
        <source>--sim and --connect exclude each other</source>
        <translation>--sim et --connect s’excluent mutuellement</translation>
    </message>
    <message>
        <source>--connect needs --key-file</source>
        <translation>--connect nécessite --key-file</translation>
    </message>
    <message>
        <source>--smoke-test needs --sim or --connect</source>
        <translation>--smoke-test nécessite --sim ou --connect</translation>
    </message>
    <message>
        <source>Write the mission report of a black-box flight log (figures as PNG, report.pdf, summary.txt/.json) into the folder given by -o, then exit. Needs no display.</source>
        <translation>Écrire le rapport de mission d’un journal de la boîte noire (figures PNG, report.pdf, summary.txt/.json) dans le dossier donné par -o, puis quitter. Aucun écran n’est nécessaire.</translation>
    </message>
    <message>
        <source>The folder for --report.</source>
        <translation>Le dossier pour --report.</translation>
    </message>
    <message>
        <source>--report needs -o DIR</source>
        <translation>--report exige -o DOSSIER</translation>
    </message>
    <message>
        <source>-o is only used with --report</source>
        <translation>-o ne sert qu’avec --report</translation>
    </message>
    <message>
        <source>Replay a black-box flight log in the station&apos;s window (timeline at the bottom; nothing is sent to a vehicle).</source>
        <translation>Rejouer un journal de la boîte noire dans la fenêtre de la station (frise en bas ; rien n’est envoyé à un véhicule).</translation>
    </message>
    <message>
        <source>With --replay: the daemon session to replay (default: the first pilot).</source>
        <translation>Avec --replay : la session du démon à rejouer (par défaut : le premier pilote).</translation>
    </message>
    <message>
        <source>--replay-session needs --replay and a session number</source>
        <translation>--replay-session exige --replay et un numéro de session</translation>
    </message>
    <message>
        <source>--replay excludes --sim, --connect and --report</source>
        <translation>--replay exclut --sim, --connect et --report</translation>
    </message>
    <message>
        <source>Connect over TLS (kestrel-onboard --tls); needs --tls-fingerprint.</source>
        <translation>Se connecter via TLS (kestrel-onboard --tls) ; nécessite --tls-fingerprint.</translation>
    </message>
    <message>
        <source>The SHA-256 fingerprint of the daemon&apos;s certificate to pin (the daemon logs it at start), with --tls.</source>
        <translation>L&apos;empreinte SHA-256 du certificat du démon à épingler (le démon la journalise au démarrage), avec --tls.</translation>
    </message>
    <message>
        <source>--tls and --tls-fingerprint need --connect</source>
        <translation>--tls et --tls-fingerprint nécessitent --connect</translation>
    </message>
    <message>
        <source>--tls and --tls-fingerprint go together (the certificate is pinned)</source>
        <translation>--tls et --tls-fingerprint vont ensemble (le certificat est épinglé)</translation>
    </message>
    <message>
        <source>--tls-fingerprint &apos;%1&apos;: expected 64 hex digits (pairs may be separated by &apos;:&apos;)</source>
        <translation>--tls-fingerprint &apos;%1&apos; : 64 chiffres hexadécimaux attendus (les paires peuvent être séparées par &apos;:&apos;)</translation>
    </message>
    <message>
        <source>With --report: the site named in the PDF&apos;s title block.</source>
        <translation>Avec --report : le site indiqué dans l&apos;en-tête du PDF.</translation>
    </message>
    <message>
        <source>With --report: the operator named in the PDF&apos;s title block.</source>
        <translation>Avec --report : l&apos;opérateur indiqué dans l&apos;en-tête du PDF.</translation>
    </message>
    <message>
        <source>--site and --operator are only used with --report</source>
        <translation>--site et --operator ne servent qu&apos;avec --report</translation>
    </message>
</context>
</TS>
