<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="de_DE">
<context>
    <name>mrc::studio::AssetLoader</name>
    <message>
        <source>%1: out of memory</source>
        <translation>%1: nicht genug Arbeitsspeicher</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AssetPanel</name>
    <message>
        <source>Colour of the asset</source>
        <translation>Farbe des Objekts</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>Darstellung</translation>
    </message>
    <message>
        <source>Colours</source>
        <translation>Farben</translation>
    </message>
    <message>
        <source>Own colours</source>
        <translation>Eigene Farben</translation>
    </message>
    <message>
        <source>Single colour</source>
        <translation>Einheitliche Farbe</translation>
    </message>
    <message>
        <source>Choose the single colour</source>
        <translation>Einheitliche Farbe wählen</translation>
    </message>
    <message>
        <source>Point size</source>
        <translation>Punktgröße</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Deckkraft</translation>
    </message>
    <message>
        <source>Import options</source>
        <translation>Importoptionen</translation>
    </message>
    <message>
        <source>Reload with these options</source>
        <translation>Mit diesen Optionen neu laden</translation>
    </message>
    <message>
        <source>Select an asset in the scene to see its properties.</source>
        <translation>Wählen Sie ein Objekt in der Szene, um seine Eigenschaften zu sehen.</translation>
    </message>
    <message>
        <source>File: %1
Format: %2

%3</source>
        <translation>Datei: %1
Format: %2

%3</translation>
    </message>
</context>
<context>
    <name>mrc::studio::FilterPanel</name>
    <message>
        <source>Source filters of the selected reconstruction</source>
        <translation>Quellfilter der ausgewählten Rekonstruktion</translation>
    </message>
    <message>
        <source>Radius crop</source>
        <translation>Radiuszuschnitt</translation>
    </message>
    <message>
        <source>Density (cell, min. splats)</source>
        <translation>Dichte (Zelle, min. Splats)</translation>
    </message>
    <message>
        <source>Minimum opacity</source>
        <translation>Mindestdeckkraft</translation>
    </message>
    <message>
        <source>Auto (median)</source>
        <translation>Automatisch (Median)</translation>
    </message>
    <message>
        <source>Removed splats:</source>
        <translation>Entfernte Splats:</translation>
    </message>
    <message>
        <source>Hide</source>
        <translation>Ausblenden</translation>
    </message>
    <message>
        <source>Dim</source>
        <translation>Abblenden</translation>
    </message>
    <message>
        <source>Show in red</source>
        <translation>Rot anzeigen</translation>
    </message>
    <message>
        <source>Colour by anisotropy ρ</source>
        <translation>Nach Anisotropie ρ einfärben</translation>
    </message>
    <message>
        <source>Open a reconstruction to filter it.</source>
        <translation>Öffnen Sie eine Rekonstruktion, um sie zu filtern.</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ</source>
        <translation>Anisotropie-Schwelle τ</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ = %1</source>
        <translation>Anisotropie-Schwelle τ = %1</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ = %1 (median)</source>
        <translation>Anisotropie-Schwelle τ = %1 (Median)</translation>
    </message>
    <message>
        <source>Kept %L1 of %L2 splats (%3 %), filtered in %4 ms</source>
        <translation>%L1 von %L2 Splats behalten (%3 %), gefiltert in %4 ms</translation>
    </message>
    <message>
        <source>Crop centre (m)</source>
        <translation>Zuschnittmitte (m)</translation>
    </message>
    <message>
        <source>Box region</source>
        <translation>Quaderbereich</translation>
    </message>
    <message>
        <source>Fit to splats</source>
        <translation>An Splats anpassen</translation>
    </message>
    <message>
        <source>Place the box around the splats, a tenth inside each side</source>
        <translation>Den Quader um die Splats legen, an jeder Seite ein Zehntel nach innen</translation>
    </message>
    <message>
        <source>%1 × %2 × %3 m</source>
        <translation>%1 × %2 × %3 m</translation>
    </message>
</context>
<context>
    <name>mrc::studio::MainWindow</name>
    <message>
        <source>MR-Compare Studio</source>
        <translation>MR-Compare Studio</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>&amp;Öffnen...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About MR-Compare Studio</source>
        <translation>Ü&amp;ber MR-Compare Studio</translation>
    </message>
    <message>
        <source>Open a reconstruction or a scan (File &gt; Open) to see what it holds.</source>
        <translation>Öffnen Sie eine Rekonstruktion oder einen Scan (Datei &gt; Öffnen), um seinen Inhalt zu sehen.</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message numerus="yes">
        <source>Opened %n file(s)</source>
        <translation>
            <numerusform>%n Datei geöffnet</numerusform><numerusform>%n Dateien geöffnet</numerusform></translation>
    </message>
    <message>
        <source>Open reconstructions and scans</source>
        <translation>Rekonstruktionen und Scans öffnen</translation>
    </message>
    <message>
        <source>About MR-Compare Studio</source>
        <translation>Über MR-Compare Studio</translation>
    </message>
    <message>
        <source>MR-Compare Studio %1
Compare 3D reconstructions with the room they came from.</source>
        <translation>MR-Compare Studio %1
Vergleichen Sie 3D-Rekonstruktionen mit dem Raum, aus dem sie stammen.</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>3D files (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;All files (*)</source>
        <translation>3D-Dateien (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Filters</source>
        <translation>Filter</translation>
    </message>
    <message>
        <source>Loading cancelled.</source>
        <translation>Laden abgebrochen.</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>Laden abgebrochen</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Still loading; try again when it is done</source>
        <translation>Es wird noch geladen; bitte danach erneut versuchen</translation>
    </message>
    <message numerus="yes">
        <source>Loading %n file(s)...</source>
        <translation>
            <numerusform>Lade %n Datei...</numerusform><numerusform>Lade %n Dateien...</numerusform></translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Szene</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Reset view</source>
        <translation>Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Isometric</source>
        <translation>&amp;Isometrisch</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>&amp;Oben</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>&amp;Vorne</translation>
    </message>
    <message>
        <source>&amp;Side by side (reconstructions | scans)</source>
        <translation>&amp;Nebeneinander (Rekonstruktionen | Scans)</translation>
    </message>
    <message>
        <source>Point (%1, %2, %3) m</source>
        <translation>Punkt (%1, %2, %3) m</translation>
    </message>
    <message>
        <source>Picked: %1</source>
        <translation>Ausgewählt: %1</translation>
    </message>
    <message>
        <source>Reloading %1...</source>
        <translation>%1 wird neu geladen...</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ParameterEditor</name>
    <message>
        <source>%1
Default: %2</source>
        <translation>%1
Standard: %2</translation>
    </message>
</context>
<context>
    <name>mrc::studio::SceneTree</name>
    <message>
        <source>Asset</source>
        <translation>Objekt</translation>
    </message>
    <message>
        <source>Elements</source>
        <translation>Elemente</translation>
    </message>
    <message>
        <source>Reconstructions</source>
        <translation>Rekonstruktionen</translation>
    </message>
    <message>
        <source>Scans</source>
        <translation>Scans</translation>
    </message>
</context>
</TS>