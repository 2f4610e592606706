<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en_US">
<context>
    <name>mrc::studio::AssetLoader</name>
    <message>
        <source>%1: out of memory</source>
        <translation>%1: out of memory</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AssetPanel</name>
    <message>
        <source>Colour of the asset</source>
        <translation>Colour of the asset</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>Appearance</translation>
    </message>
    <message>
        <source>Colours</source>
        <translation>Colours</translation>
    </message>
    <message>
        <source>Own colours</source>
        <translation>Own colours</translation>
    </message>
    <message>
        <source>Single colour</source>
        <translation>Single colour</translation>
    </message>
    <message>
        <source>Choose the single colour</source>
        <translation>Choose the single colour</translation>
    </message>
    <message>
        <source>Point size</source>
        <translation>Point size</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacity</translation>
    </message>
    <message>
        <source>Import options</source>
        <translation>Import options</translation>
    </message>
    <message>
        <source>Reload with these options</source>
        <translation>Reload with these options</translation>
    </message>
    <message>
        <source>Select an asset in the scene to see its properties.</source>
        <translation>Select an asset in the scene to see its properties.</translation>
    </message>
    <message>
        <source>File: %1
Format: %2

%3</source>
        <translation>File: %1
Format: %2

%3</translation>
    </message>
</context>
<context>
    <name>mrc::studio::FilterPanel</name>
    <message>
        <source>Source filters of the selected reconstruction</source>
        <translation>Source filters of the selected reconstruction</translation>
    </message>
    <message>
        <source>Radius crop</source>
        <translation>Radius crop</translation>
    </message>
    <message>
        <source>Density (cell, min. splats)</source>
        <translation>Density (cell, min. splats)</translation>
    </message>
    <message>
        <source>Minimum opacity</source>
        <translation>Minimum opacity</translation>
    </message>
    <message>
        <source>Auto (median)</source>
        <translation>Auto (median)</translation>
    </message>
    <message>
        <source>Removed splats:</source>
        <translation>Removed splats:</translation>
    </message>
    <message>
        <source>Hide</source>
        <translation>Hide</translation>
    </message>
    <message>
        <source>Dim</source>
        <translation>Dim</translation>
    </message>
    <message>
        <source>Show in red</source>
        <translation>Show in red</translation>
    </message>
    <message>
        <source>Colour by anisotropy ρ</source>
        <translation>Colour by anisotropy ρ</translation>
    </message>
    <message>
        <source>Open a reconstruction to filter it.</source>
        <translation>Open a reconstruction to filter it.</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ</source>
        <translation>Anisotropy threshold τ</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ = %1</source>
        <translation>Anisotropy threshold τ = %1</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ = %1 (median)</source>
        <translation>Anisotropy threshold τ = %1 (median)</translation>
    </message>
    <message>
        <source>Kept %L1 of %L2 splats (%3 %), filtered in %4 ms</source>
        <translation>Kept %L1 of %L2 splats (%3 %), filtered in %4 ms</translation>
    </message>
    <message>
        <source>Crop centre (m)</source>
        <translation>Crop centre (m)</translation>
    </message>
    <message>
        <source>Box region</source>
        <translation>Box region</translation>
    </message>
    <message>
        <source>Fit to splats</source>
        <translation>Fit to splats</translation>
    </message>
    <message>
        <source>Place the box around the splats, a tenth inside each side</source>
        <translation>Place the box around the splats, a tenth inside each side</translation>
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
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>&amp;Open...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>&amp;About MR-Compare Studio</source>
        <translation>&amp;About MR-Compare Studio</translation>
    </message>
    <message>
        <source>Open a reconstruction or a scan (File &gt; Open) to see what it holds.</source>
        <translation>Open a reconstruction or a scan (File &gt; Open) to see what it holds.</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Ready</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Error: %1</translation>
    </message>
    <message numerus="yes">
        <source>Opened %n file(s)</source>
        <translation>
            <numerusform>%n file</numerusform><numerusform>%n files</numerusform></translation>
    </message>
    <message>
        <source>Open reconstructions and scans</source>
        <translation>Open reconstructions and scans</translation>
    </message>
    <message>
        <source>About MR-Compare Studio</source>
        <translation>About MR-Compare Studio</translation>
    </message>
    <message>
        <source>MR-Compare Studio %1
Compare 3D reconstructions with the room they came from.</source>
        <translation>MR-Compare Studio %1
Compare 3D reconstructions with the room they came from.</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Log</translation>
    </message>
    <message>
        <source>3D files (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;All files (*)</source>
        <translation>3D files (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;All files (*)</translation>
    </message>
    <message>
        <source>Filters</source>
        <translation>Filters</translation>
    </message>
    <message>
        <source>Loading cancelled.</source>
        <translation>Loading cancelled.</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>Loading cancelled</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Open &amp;Recent</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Still loading; try again when it is done</source>
        <translation>Still loading; try again when it is done</translation>
    </message>
    <message numerus="yes">
        <source>Loading %n file(s)...</source>
        <translation>
            <numerusform>%n file</numerusform><numerusform>%n files</numerusform></translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Scene</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Properties</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>&amp;Reset view</source>
        <translation>&amp;Reset view</translation>
    </message>
    <message>
        <source>&amp;Isometric</source>
        <translation>&amp;Isometric</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>&amp;Top</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>&amp;Front</translation>
    </message>
    <message>
        <source>&amp;Side by side (reconstructions | scans)</source>
        <translation>&amp;Side by side (reconstructions | scans)</translation>
    </message>
    <message>
        <source>Point (%1, %2, %3) m</source>
        <translation>Point (%1, %2, %3) m</translation>
    </message>
    <message>
        <source>Picked: %1</source>
        <translation>Picked: %1</translation>
    </message>
    <message>
        <source>Reloading %1...</source>
        <translation>Reloading %1...</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ParameterEditor</name>
    <message>
        <source>%1
Default: %2</source>
        <translation>%1
Default: %2</translation>
    </message>
</context>
<context>
    <name>mrc::studio::SceneTree</name>
    <message>
        <source>Asset</source>
        <translation>Asset</translation>
    </message>
    <message>
        <source>Elements</source>
        <translation>Elements</translation>
    </message>
    <message>
        <source>Reconstructions</source>
        <translation>Reconstructions</translation>
    </message>
    <message>
        <source>Scans</source>
        <translation>Scans</translation>
    </message>
</context>
</TS>