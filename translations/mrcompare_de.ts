<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="de_DE">
<context>
    <name>AssetFacts</name>
    <message>
        <source>metres</source>
        <translation>Meter</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>Zentimeter</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>Millimeter</translation>
    </message>
    <message>
        <source>inches</source>
        <translation>Zoll</translation>
    </message>
    <message>
        <source>feet</source>
        <translation>Fuß</translation>
    </message>
    <message>
        <source>format</source>
        <translation>Format</translation>
    </message>
    <message>
        <source>3D Gaussian splats</source>
        <translation>3D-Gaussian-Splats</translation>
    </message>
    <message>
        <source>triangle mesh</source>
        <translation>Dreiecksnetz</translation>
    </message>
    <message>
        <source>point cloud</source>
        <translation>Punktwolke</translation>
    </message>
    <message>
        <source>read by the '%1' importer</source>
        <translation>gelesen vom Importer „%1“</translation>
    </message>
    <message>
        <source>file size</source>
        <translation>Dateigröße</translation>
    </message>
    <message>
        <source>%1; in memory %2</source>
        <translation>%1; im Speicher %2</translation>
    </message>
    <message>
        <source>splats</source>
        <translation>Splats</translation>
    </message>
    <message>
        <source>vertices</source>
        <translation>Eckpunkte</translation>
    </message>
    <message>
        <source>points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>faces</source>
        <translation>Flächen</translation>
    </message>
    <message numerus="yes">
        <source>%1; %n texture(s)</source>
        <translation>
            <numerusform>%1; %n Textur</numerusform><numerusform>%1; %n Texturen</numerusform></translation>
    </message>
    <message>
        <source>, scaled to metres</source>
        <translation>, in Meter umgerechnet</translation>
    </message>
    <message>
        <source>; the file's up axis %1</source>
        <translation>; Hochachse der Datei %1</translation>
    </message>
    <message>
        <source>units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <source>up</source>
        <translation>Hochachse</translation>
    </message>
    <message>
        <source>+y, as in the file</source>
        <translation>+y, wie in der Datei</translation>
    </message>
    <message>
        <source>the file's %1, turned to the world's +y</source>
        <translation>%1 der Datei, zur +y-Achse der Welt gedreht</translation>
    </message>
    <message>
        <source>bounds (m)</source>
        <translation>Grenzen (m)</translation>
    </message>
    <message>
        <source>bounds</source>
        <translation>Grenzen</translation>
    </message>
    <message>
        <source>size (m)</source>
        <translation>Größe (m)</translation>
    </message>
    <message>
        <source>size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>normals</source>
        <translation>Normalen</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>colours</source>
        <translation>Farben</translation>
    </message>
    <message>
        <source>scalar fields</source>
        <translation>Skalarfelder</translation>
    </message>
    <message>
        <source>SH degree</source>
        <translation>SH-Grad</translation>
    </message>
    <message>
        <source>2D Gaussians (surfels)</source>
        <translation>2D-Gauß-Verteilungen (Surfels)</translation>
    </message>
    <message>
        <source>antialiased</source>
        <translation>kantengeglättet</translation>
    </message>
    <message>
        <source>axes</source>
        <translation>Achsen</translation>
    </message>
    <message>
        <source>mean opacity</source>
        <translation>mittlere Deckkraft</translation>
    </message>
    <message>
        <source>anisotropy ρ</source>
        <translation>Anisotropie ρ</translation>
    </message>
    <message>
        <source>min %1  median %2  max %3</source>
        <translation>Min. %1  Median %2  Max. %3</translation>
    </message>
    <message>
        <source>log10 ρ histogram (half decades from %1 to %2)</source>
        <translation>log10-ρ-Histogramm (halbe Dekaden von %1 bis %2)</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
</context>
<context>
    <name>PipelineParameters</name>
    <message>
        <source>Apply the source filters below to the reconstruction</source>
        <translation>Die folgenden Quellfilter auf die Rekonstruktion anwenden</translation>
    </message>
    <message>
        <source>Keep source points within this distance of the crop centre (paper: 10 m)</source>
        <translation>Quellpunkte innerhalb dieses Abstands vom Zuschnittzentrum behalten (Paper: 10 m)</translation>
    </message>
    <message>
        <source>Cell size of the voxel-hash density filter on the source (paper: 0.2 m)</source>
        <translation>Zellgröße des Voxel-Hash-Dichtefilters der Quelle (Paper: 0,2 m)</translation>
    </message>
    <message>
        <source>Keep a source point when its cell holds at least this many (paper: 3; 1 = off)</source>
        <translation>Einen Quellpunkt behalten, wenn seine Zelle mindestens so viele enthält (Paper: 3; 1 = aus)</translation>
    </message>
    <message>
        <source>Anisotropy threshold: keep splats with min σ / max σ at most this; -1 = the median (paper's default)</source>
        <translation>Anisotropieschwelle: Splats mit min σ / max σ höchstens diesem Wert behalten; -1 = der Median (Vorgabe des Papers)</translation>
    </message>
    <message>
        <source>Keep splats at least this opaque (0 = off)</source>
        <translation>Splats mit mindestens dieser Deckkraft behalten (0 = aus)</translation>
    </message>
    <message>
        <source>Meshes: register this many area-weighted samples of the surface (0 = the mesh's vertices)</source>
        <translation>Netze: so viele flächengewichtete Proben der Oberfläche registrieren (0 = die Eckpunkte des Netzes)</translation>
    </message>
    <message>
        <source>Apply the density filter to the scan (removes transient returns)</source>
        <translation>Den Dichtefilter auf den Scan anwenden (entfernt flüchtige Messpunkte)</translation>
    </message>
    <message>
        <source>Cell size of the scan's density filter (paper: 0.2 m)</source>
        <translation>Zellgröße des Dichtefilters des Scans (Paper: 0,2 m)</translation>
    </message>
    <message>
        <source>Keep a scan point when its cell holds at least this many (paper: 3)</source>
        <translation>Einen Scanpunkt behalten, wenn seine Zelle mindestens so viele enthält (Paper: 3)</translation>
    </message>
    <message>
        <source>Voxel size both clouds are downsampled to for features (paper: 0.1 m)</source>
        <translation>Voxelgröße, auf die beide Wolken für die Merkmale ausgedünnt werden (Paper: 0,1 m)</translation>
    </message>
    <message>
        <source>Radius of the normal estimation (paper: 0.4 m)</source>
        <translation>Radius der Normalenschätzung (Paper: 0,4 m)</translation>
    </message>
    <message>
        <source>Radius of the FPFH descriptors (paper: 0.8 m)</source>
        <translation>Radius der FPFH-Deskriptoren (Paper: 0,8 m)</translation>
    </message>
    <message>
        <source>Keep only matches that are each other's nearest in feature space</source>
        <translation>Nur Zuordnungen behalten, die im Merkmalsraum gegenseitig die nächsten sind</translation>
    </message>
    <message>
        <source>When mutual matching keeps fewer than this, every forward match is kept (sparse clouds)</source>
        <translation>Behält die gegenseitige Zuordnung weniger als dies, wird jede Vorwärtszuordnung behalten (dünne Wolken)</translation>
    </message>
    <message>
        <source>When the coarse stage finds too small a consistent set among the mutual matches, run it again on every forward match</source>
        <translation>Findet die Grobstufe unter den gegenseitigen Zuordnungen eine zu kleine stimmige Menge, läuft sie erneut auf jeder Vorwärtszuordnung</translation>
    </message>
    <message>
        <source>Lowe's ratio test threshold (1 = off; off by default: rooms are repetitive)</source>
        <translation>Schwelle von Lowes Verhältnistest (1 = aus; standardmäßig aus: Räume wiederholen sich)</translation>
    </message>
    <message>
        <source>Keypoints per cloud at most: a larger room is downsampled more coarsely for features (0 = no limit)</source>
        <translation>Höchstzahl Schlüsselpunkte je Wolke: ein größerer Raum wird für die Merkmale gröber ausgedünnt (0 = keine Grenze)</translation>
    </message>
    <message>
        <source>Keep at most this many correspondences, the best by descriptor distance</source>
        <translation>Höchstens so viele Korrespondenzen behalten, die besten nach Deskriptorabstand</translation>
    </message>
    <message>
        <source>TLS-clique noise bound β: the largest error of an inlier correspondence (paper: 0.1 m)</source>
        <translation>Rauschgrenze β von TLS-Clique: der größte Fehler einer Inlier-Korrespondenz (Paper: 0,1 m)</translation>
    </message>
    <message>
        <source>Time budget of the exact maximum-clique search; the heuristic clique otherwise</source>
        <translation>Zeitbudget der exakten Suche nach der größten Clique; sonst die heuristische Clique</translation>
    </message>
    <message>
        <source>Estimate a scale too (for reconstructions of unknown scale)</source>
        <translation>Auch einen Maßstab schätzen (für Rekonstruktionen unbekannten Maßstabs)</translation>
    </message>
    <message>
        <source>Fewer clique members than this: the coarse result is invalid</source>
        <translation>Weniger Cliquenmitglieder als dies: das Grobergebnis ist ungültig</translation>
    </message>
    <message>
        <source>TurboClique: two matches are compatible when their lengths differ by less than this</source>
        <translation>TurboClique: zwei Zuordnungen sind verträglich, wenn ihre Längen um weniger als dies abweichen</translation>
    </message>
    <message>
        <source>TurboClique: pivot edges by second-order compatibility</source>
        <translation>TurboClique: Pivot-Kanten nach Verträglichkeit zweiter Ordnung</translation>
    </message>
    <message>
        <source>TurboClique: a match within this of a hypothesis is an inlier</source>
        <translation>TurboClique: eine Zuordnung innerhalb dieses Abstands zu einer Hypothese ist ein Inlier</translation>
    </message>
    <message>
        <source>RANSAC iterations (paper: 200; robust preset 100 000)</source>
        <translation>RANSAC-Iterationen (Paper: 200; Voreinstellung robust: 100 000)</translation>
    </message>
    <message>
        <source>RANSAC correspondence distance (paper: 0.25 m)</source>
        <translation>RANSAC-Korrespondenzabstand (Paper: 0,25 m)</translation>
    </message>
    <message>
        <source>RANSAC: sampled points at least this far apart (paper: 0.05 m)</source>
        <translation>RANSAC: Stichprobenpunkte mindestens so weit auseinander (Paper: 0,05 m)</translation>
    </message>
    <message>
        <source>RANSAC random seed (same seed, same result)</source>
        <translation>RANSAC-Startwert (gleicher Startwert, gleiches Ergebnis)</translation>
    </message>
    <message>
        <source>FGR iterations (FGR's default: 64)</source>
        <translation>FGR-Iterationen (FGR-Vorgabe: 64)</translation>
    </message>
    <message>
        <source>FGR: final scale of the Geman-McClure kernel</source>
        <translation>FGR: Endmaßstab des Geman-McClure-Kerns</translation>
    </message>
    <message>
        <source>Fine stage: pairs farther apart than this are ignored (paper: 0.2 m)</source>
        <translation>Feinstufe: weiter entfernte Paare werden nicht beachtet (Paper: 0,2 m)</translation>
    </message>
    <message>
        <source>VGICP voxel size (paper: 0.3 m)</source>
        <translation>VGICP-Voxelgröße (Paper: 0,3 m)</translation>
    </message>
    <message>
        <source>Neighbours for each point's covariance (GICP, VGICP)</source>
        <translation>Nachbarn für die Kovarianz jedes Punkts (GICP, VGICP)</translation>
    </message>
    <message>
        <source>Fine stage iterations at most (paper: 300)</source>
        <translation>Höchstzahl Iterationen der Feinstufe (Paper: 300)</translation>
    </message>
    <message>
        <source>Both clouds are downsampled to this for the fine stage</source>
        <translation>Beide Wolken werden für die Feinstufe darauf ausgedünnt</translation>
    </message>
    <message>
        <source>A source point within this of the scan counts as an inlier of the result</source>
        <translation>Ein Quellpunkt innerhalb dieses Abstands zum Scan zählt als Inlier des Ergebnisses</translation>
    </message>
    <message>
        <source>Verdict: how far the check for a better place shifts the result, each way</source>
        <translation>Urteil: wie weit die Suche nach einer besseren Stelle das Ergebnis verschiebt, in jede Richtung</translation>
    </message>
    <message>
        <source>Verdict: how far a turned placement may move along each of the scan's axes to lay its profile over the scan's, each way</source>
        <translation>Urteil: wie weit eine gedrehte Lage entlang jeder Scanachse rücken darf, um ihr Profil auf das des Scans zu legen, in jede Richtung</translation>
    </message>
    <message>
        <source>Verdict: also try the placement turned by each symmetry of a box-like room, and take one that fits clearly better (1 = on)</source>
        <translation>Urteil: auch die um jede Symmetrie eines quaderförmigen Raums gedrehte Lage prüfen und eine deutlich besser passende nehmen (1 = an)</translation>
    </message>
    <message>
        <source>Below this share of inliers the result is invalid</source>
        <translation>Unter diesem Inlier-Anteil ist das Ergebnis ungültig</translation>
    </message>
    <message>
        <source>Length unit of the file's coordinates: auto (what the file states; otherwise metres, or millimetres when the model is over 100 units across, with a warning), m, cm, mm, in or ft</source>
        <translation>Längeneinheit der Koordinaten der Datei: auto (was die Datei nennt; sonst Meter, oder Millimeter, wenn das Modell über 100 Einheiten misst, mit einer Warnung), m, cm, mm, in oder ft</translation>
    </message>
    <message>
        <source>Axes the file's coordinates are in: auto (RUB for versions 3-4 as the specification says, RDF for older files), RUB or RDF; splats are converted to RDF</source>
        <translation>Achsen, in denen die Koordinaten der Datei stehen: auto (RUB für die Versionen 3-4, wie die Spezifikation sagt, RDF für ältere Dateien), RUB oder RDF; Splats werden nach RDF umgerechnet</translation>
    </message>
    <message>
        <source>The points are in Unity's left-handed axes (as the headset app writes them): negate z into the right-handed frame</source>
        <translation>Die Punkte stehen in Unitys linkshändigen Achsen (wie die Headset-App sie schreibt): z wird für das rechtshändige System negiert</translation>
    </message>
    <message>
        <source>The file's axis that points up: auto (what the file or its format states, else a guess from a room's shape, else +y), or +x, -x, +y, -y, +z, -z</source>
        <translation>Die Achse der Datei, die nach oben zeigt: auto (was die Datei oder ihr Format nennt, sonst eine Schätzung aus der Form eines Raums, sonst +y), oder +x, -x, +y, -y, +z, -z</translation>
    </message>
</context>
<context>
    <name>ReadWarning</name>
    <message>
        <source>%1: the file states no unit and spans %2 units: taken as millimetres (set %3 to override)</source>
        <translation>%1: Die Datei nennt keine Einheit und umfasst %2 Einheiten: als Millimeter gelesen (%3 ändert das)</translation>
    </message>
    <message>
        <source>%1: texture '%2' could not be read; the material is shown untextured</source>
        <translation>%1: Textur „%2“ konnte nicht gelesen werden; das Material wird ohne Textur gezeigt</translation>
    </message>
    <message>
        <source>%1: skipped %2 faces that are not triangles</source>
        <translation>%1: %2 Flächen übersprungen, die keine Dreiecke sind</translation>
    </message>
    <message>
        <source>%1: dropped %2 faces with NaN or infinite vertices</source>
        <translation>%1: %2 Flächen mit NaN- oder unendlichen Eckpunkten verworfen</translation>
    </message>
    <message>
        <source>%1: material library not found; materials use the default grey</source>
        <translation>%1: Materialbibliothek nicht gefunden; Materialien erscheinen im Standardgrau</translation>
    </message>
    <message>
        <source>%1: texture '%2' could not be read</source>
        <translation>%1: Textur „%2“ konnte nicht gelesen werden</translation>
    </message>
    <message>
        <source>%1: skipped %2 faces with missing or out-of-range references</source>
        <translation>%1: %2 Flächen mit fehlenden oder ungültigen Verweisen übersprungen</translation>
    </message>
    <message>
        <source>%1: skipped %2 degenerate triangles</source>
        <translation>%1: %2 entartete Dreiecke übersprungen</translation>
    </message>
    <message>
        <source>%1: ignored vertex properties: %2</source>
        <translation>%1: ignorierte Vertex-Eigenschaften: %2</translation>
    </message>
    <message>
        <source>%1: splat %2: dropped %3 splats with NaN or infinite values (this is the first)</source>
        <translation>%1: Splat %2: %3 Splats mit NaN- oder unendlichen Werten verworfen (dies ist der erste)</translation>
    </message>
    <message>
        <source>%1: splat %2: %3 splats had a zero rotation quaternion, replaced by identity (this is the first)</source>
        <translation>%1: Splat %2: %3 Splats hatten ein Null-Rotationsquaternion, durch die Identität ersetzt (dies ist der erste)</translation>
    </message>
    <message>
        <source>%1: %2 %3: dropped %4 points with NaN or infinite coordinates (this is the first)</source>
        <translation>%1: %2 %3: %4 Punkte mit NaN- oder unendlichen Koordinaten verworfen (dies ist der erste)</translation>
    </message>
    <message>
        <source>%1: %2 quaternions had an invalid tag (identity used)</source>
        <translation>%1: %2 Quaternionen hatten eine ungültige Kennung (Identität verwendet)</translation>
    </message>
    <message>
        <source>%1: header says %2 splats, sections hold %3</source>
        <translation>%1: Der Kopf nennt %2 Splats, die Abschnitte enthalten %3</translation>
    </message>
    <message>
        <source>%1: SH degree 4 is kept only up to degree 3</source>
        <translation>%1: SH-Grad 4 wird nur bis Grad 3 behalten</translation>
    </message>
    <message>
        <source>%1: %2 bytes after the splat data ignored (extension records)</source>
        <translation>%1: %2 Bytes nach den Splat-Daten ignoriert (Erweiterungsdatensätze)</translation>
    </message>
    <message>
        <source>%1: %2 bytes after the splat data ignored</source>
        <translation>%1: %2 Bytes nach den Splat-Daten ignoriert</translation>
    </message>
    <message>
        <source>%1: byte %2: SPZ extension %3 (%4 bytes) not interpreted</source>
        <translation>%1: Byte %2: SPZ-Erweiterung %3 (%4 Bytes) nicht ausgewertet</translation>
    </message>
    <message>
        <source>%1: byte %2: extra stream %3 ignored</source>
        <translation>%1: Byte %2: zusätzlicher Datenstrom %3 ignoriert</translation>
    </message>
    <message>
        <source>%1: %2 trailing bytes ignored</source>
        <translation>%1: %2 überzählige Bytes am Ende ignoriert</translation>
    </message>
    <message>
        <source>%1: dropped %2 points with NaN or infinite coordinates</source>
        <translation>%1: %2 Punkte mit NaN- oder unendlichen Koordinaten verworfen</translation>
    </message>
    <message>
        <source>%1: up axis %2, %3</source>
        <translation>%1: Hochachse %2, %3</translation>
    </message>
</context>
<context>
    <name>RegistrationReport</name>
    <message>
        <source>Distance of each source point to the scan</source>
        <translation>Abstand jedes Quellpunkts zum Scan</translation>
    </message>
    <message>
        <source>cm</source>
        <translation>cm</translation>
    </message>
    <message>
        <source>points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>distance to the nearest scan point, cm</source>
        <translation>Abstand zum nächsten Scanpunkt, cm</translation>
    </message>
    <message>
        <source>the source or target file is not available: no pictures and no residual map</source>
        <translation>die Quell- oder Zieldatei ist nicht verfügbar: keine Bilder und keine Residuenkarte</translation>
    </message>
    <message>
        <source>Fine stage: cost</source>
        <translation>Feinstufe: Kosten</translation>
    </message>
    <message>
        <source>Fine stage: inliers</source>
        <translation>Feinstufe: Inlier</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>Iteration</translation>
    </message>
    <message>
        <source>cost</source>
        <translation>Kosten</translation>
    </message>
    <message>
        <source>inliers</source>
        <translation>Inlier</translation>
    </message>
    <message>
        <source>no overlay or residual-map picture: %1</source>
        <translation>kein Überlagerungs- oder Residuenbild: %1</translation>
    </message>
    <message>
        <source>Registration report</source>
        <translation>Registrierungsbericht</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <source>Doubtful: the pose may be wrong</source>
        <translation>Zweifelhaft: die Lage kann falsch sein</translation>
    </message>
    <message>
        <source>Registration failed</source>
        <translation>Registrierung fehlgeschlagen</translation>
    </message>
    <message>
        <source>Registered, with doubts</source>
        <translation>Registriert, mit Zweifeln</translation>
    </message>
    <message>
        <source>Registered</source>
        <translation>Registriert</translation>
    </message>
    <message>
        <source>%1 % of the source within %2 cm of the scan, inlier RMSE %3 cm</source>
        <translation>%1 % der Quelle innerhalb von %2 cm zum Scan, Inlier-RMSE %3 cm</translation>
    </message>
    <message>
        <source>Residuals: %1 % within 1 cm, %2 % within 2 cm, %3 % within 5 cm; median %4 cm</source>
        <translation>Residuen: %1 % innerhalb 1 cm, %2 % innerhalb 2 cm, %3 % innerhalb 5 cm; Median %4 cm</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>Eingaben</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>read as %1, up %2 (%3)</source>
        <translation>gelesen als %1, oben %2 (%3)</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>%1 source (%2 after filters), %3 target (%4 after filters)</source>
        <translation>%1 Quelle (%2 nach den Filtern), %3 Ziel (%4 nach den Filtern)</translation>
    </message>
    <message>
        <source>Anchored to</source>
        <translation>Verankert an</translation>
    </message>
    <message>
        <source>%1 %2, up %3</source>
        <translation>%1 %2, oben %3</translation>
    </message>
    <message>
        <source>Transform (source to target, metres)</source>
        <translation>Transformation (Quelle zum Ziel, Meter)</translation>
    </message>
    <message>
        <source>Quaternion (w, x, y, z) %1; translation %2 m</source>
        <translation>Quaternion (w, x, y, z) %1; Verschiebung %2 m</translation>
    </message>
    <message>
        <source>; max clique %1 (exact)</source>
        <translation>; größte Clique %1 (exakt)</translation>
    </message>
    <message>
        <source>; max clique %1 (the exact search hit its time budget: the best found)</source>
        <translation>; größte Clique %1 (die exakte Suche erreichte ihr Zeitbudget: die beste gefundene)</translation>
    </message>
    <message>
        <source>Methods: coarse %1, fine %2; %3 correspondences, %4 coarse inliers%5.</source>
        <translation>Verfahren: grob %1, fein %2; %3 Korrespondenzen, %4 grobe Inlier%5.</translation>
    </message>
    <message>
        <source>Time:%1</source>
        <translation>Zeit:%1</translation>
    </message>
    <message>
        <source>Overlay: the registered source in orange, see-through, over the scan in blue; where they coincide the two mix</source>
        <translation>Überlagerung: die registrierte Quelle in Orange, durchscheinend, über dem Scan in Blau; wo sie sich decken, mischen sich beide</translation>
    </message>
    <message>
        <source>Residuals and convergence</source>
        <translation>Residuen und Konvergenz</translation>
    </message>
    <message>
        <source>Residual map: each source point by its distance to the nearest scan point (the scan in grey), on the scale below</source>
        <translation>Residuenkarte: jeder Quellpunkt nach seinem Abstand zum nächsten Scanpunkt (der Scan in Grau), auf der Skala darunter</translation>
    </message>
    <message>
        <source>Residual histogram; the last bar holds %1 cm and beyond</source>
        <translation>Residuenhistogramm; der letzte Balken enthält %1 cm und mehr</translation>
    </message>
    <message>
        <source>Residual histogram (dashed: %1 cm); the last bar holds %2 cm and beyond</source>
        <translation>Residuenhistogramm (gestrichelt: %1 cm); der letzte Balken enthält %2 cm und mehr</translation>
    </message>
    <message>
        <source>Fine stage: cost and inliers per iteration</source>
        <translation>Feinstufe: Kosten und Inlier je Iteration</translation>
    </message>
    <message>
        <source>No fine stage ran.</source>
        <translation>Es lief keine Feinstufe.</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>The settings of the stages that ran (%1); the others' are in the result document.</source>
        <translation>Die Einstellungen der ausgeführten Stufen (%1); die übrigen stehen im Ergebnisdokument.</translation>
    </message>
    <message>
        <source>methods not recorded</source>
        <translation>Verfahren nicht aufgezeichnet</translation>
    </message>
    <message>
        <source>auto (the median ρ: %1 used)</source>
        <translation>automatisch (der Median von ρ: %1 verwendet)</translation>
    </message>
    <message>
        <source>auto (the median ρ)</source>
        <translation>automatisch (der Median von ρ)</translation>
    </message>
</context>
<context>
    <name>Scale</name>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>as the paper's</source>
        <translation>wie im Paper</translation>
    </message>
    <message>
        <source>the paper's × %1</source>
        <translation>die des Papers × %1</translation>
    </message>
    <message>
        <source>the paper's / %1</source>
        <translation>die des Papers / %1</translation>
    </message>
    <message>
        <source>voxel %1 set: the other lengths × %2</source>
        <translation>Voxel %1 gesetzt: die anderen Längen × %2</translation>
    </message>
    <message>
        <source>fixed: voxel %1 as the preset gives it</source>
        <translation>fest: Voxel %1, wie die Voreinstellung ihn vorgibt</translation>
    </message>
    <message>
        <source>voxel %1 (%2), radii and distances %3 (set by the spacing)</source>
        <translation>Voxel %1 (%2), Radien und Abstände %3 (durch den Punktabstand bestimmt)</translation>
    </message>
    <message>
        <source>voxel %1 (%2), radii and distances %3 (set by the thickness)</source>
        <translation>Voxel %1 (%2), Radien und Abstände %3 (durch die Dicke bestimmt)</translation>
    </message>
    <message>
        <source>auto: median spacing %1 / %2, thickness %3 / %4, noise %5 / %6 (source / scan) → %7</source>
        <translation>auto: Median-Punktabstand %1 / %2, Dicke %3 / %4, Rauschen %5 / %6 (Quelle / Scan) → %7</translation>
    </message>
    <message>
        <source>%1, fine stage GICP (sparse points)</source>
        <translation>%1, Feinregistrierung GICP (dünne Punkte)</translation>
    </message>
    <message>
        <source>%1, fitness within %2 (set by the noise)</source>
        <translation>%1, Fitness innerhalb von %2 (durch das Rauschen bestimmt)</translation>
    </message>
</context>
<context>
    <name>Setting</name>
    <message>
        <source>the units option</source>
        <translation>Einheiten unter Importoptionen</translation>
    </message>
    <message>
        <source>up=+y</source>
        <translation>Hochachse +y unter Importoptionen</translation>
    </message>
    <message>
        <source>--voxel %1</source>
        <translation>Voxel %1 m</translation>
    </message>
    <message>
        <source>--density off</source>
        <translation>Dichte aus unter Zielfilter (der Scan)</translation>
    </message>
    <message>
        <source>--radius</source>
        <translation>Zuschnittradius (Parameter)</translation>
    </message>
    <message>
        <source>--coarse tls</source>
        <translation>Grob: TLS-clique</translation>
    </message>
    <message>
        <source>--coarse none --initial FILE</source>
        <translation>Punktpaare, dann Von hier verfeinern</translation>
    </message>
    <message>
        <source>--retry</source>
        <translation>ein erneuter Versuch</translation>
    </message>
    <message>
        <source>--coarse ransac</source>
        <translation>Grob: RANSAC</translation>
    </message>
</context>
<context>
    <name>UpAxis</name>
    <message>
        <source>guessed from the shape: %1 m along %2 against %3 m and %4 m (a room lies flat); %5 keeps the file's axes</source>
        <translation>aus der Form geschätzt: %1 m entlang %2 gegenüber %3 m und %4 m (ein Raum liegt flach); %5 behält die Achsen der Datei</translation>
    </message>
    <message>
        <source>guessed from the normals: %1 % face a viewer looking along +z, as in a depth camera's frame (x right, y down, z forward); %2 keeps the file's axes</source>
        <translation>aus den Normalen geschätzt: %1 % zeigen zu einem Betrachter, der entlang +z blickt, wie im Koordinatensystem einer Tiefenkamera (x rechts, y unten, z vorne); %2 behält die Achsen der Datei</translation>
    </message>
    <message>
        <source>as chosen (up=%1)</source>
        <translation>wie gewählt (up=%1)</translation>
    </message>
    <message>
        <source>the file states %1</source>
        <translation>die Datei nennt %1</translation>
    </message>
    <message>
        <source>3DGS in COLMAP's camera axes (RDF): y points down</source>
        <translation>3DGS in den Kameraachsen von COLMAP (RDF): y zeigt nach unten</translation>
    </message>
    <message>
        <source>the format's axes (%1): y points up</source>
        <translation>die Achsen des Formats (%1): y zeigt nach oben</translation>
    </message>
    <message>
        <source>no statement: +y, as the world</source>
        <translation>keine Angabe: +y, wie die Welt</translation>
    </message>
    <message>
        <source>%1 (the format's convention says %2)</source>
        <translation>%1 (die Konvention des Formats nennt %2)</translation>
    </message>
    <message>
        <source>the format's convention: %1</source>
        <translation>die Konvention des Formats: %1</translation>
    </message>
</context>
<context>
    <name>Verdict</name>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>%1: %2 inliers: the coarse stage is unreliable</source>
        <translation>%1: %2 Inlier: die Grobregistrierung ist unzuverlässig</translation>
    </message>
    <message>
        <source>%1: at least 3 correspondences are needed</source>
        <translation>%1: mindestens 3 Korrespondenzen sind nötig</translation>
    </message>
    <message>
        <source>%1: no compatible pair of correspondences</source>
        <translation>%1: kein verträgliches Paar von Korrespondenzen</translation>
    </message>
    <message>
        <source>fine stage needs at least 3 points on each side</source>
        <translation>die Feinregistrierung braucht mindestens 3 Punkte auf jeder Seite</translation>
    </message>
    <message>
        <source>fine stage lost its correspondences (%1 within %2 m)</source>
        <translation>die Feinregistrierung verlor ihre Korrespondenzen (%1 innerhalb von %2 m)</translation>
    </message>
    <message>
        <source>did not converge in %1 iterations (the result may still be good: see the fitness)</source>
        <translation>nicht in %1 Iterationen konvergiert (das Ergebnis kann trotzdem gut sein: siehe die Fitness)</translation>
    </message>
    <message>
        <source>(%1, %2, %3)</source>
        <translation>(%1; %2; %3)</translation>
    </message>
    <message>
        <source>better, though not clearly</source>
        <translation>besser, wenn auch nicht deutlich</translation>
    </message>
    <message>
        <source>nearly as well</source>
        <translation>fast ebenso gut</translation>
    </message>
    <message>
        <source>the density filter (cells of %1 m, 3 points) removed most points, as it does on sparse scans: %2</source>
        <translation>der Dichtefilter (Zellen von %1 m, 3 Punkte) entfernte die meisten Punkte, wie bei dünnen Scans: %2</translation>
    </message>
    <message>
        <source>a larger %1, or check that the files hold the clouds you meant</source>
        <translation>ein größerer %1, oder prüfen, ob die Dateien die gemeinten Punktwolken enthalten</translation>
    </message>
    <message>
        <source>the fine stage alone needs a start near the truth: run with a coarse stage (%1), or place the source nearer first</source>
        <translation>die Feinregistrierung allein braucht einen Start nahe der Wahrheit: mit einer Grobregistrierung ausführen (%1) oder die Quelle zuerst näher platzieren</translation>
    </message>
    <message>
        <source>few feature matches; a larger voxel (%1), or %2</source>
        <translation>wenige Merkmalsübereinstimmungen; ein größeres Voxel (%1) oder %2</translation>
    </message>
    <message>
        <source>%1 or %2, %3, or %4 (which tries these); if the clouds overlap only in part, fitness counts the whole source</source>
        <translation>%1 oder %2, %3 oder %4 (das diese versucht); wenn sich die Wolken nur teilweise überlappen, zählt die Fitness die ganze Quelle</translation>
    </message>
    <message>
        <source>try: %1</source>
        <translation>Vorschlag: %1</translation>
    </message>
    <message>
        <source>twice the scale (voxel %1 m)</source>
        <translation>doppelter Maßstab (Voxel %1 m)</translation>
    </message>
    <message>
        <source>half the scale (voxel %1 m)</source>
        <translation>halber Maßstab (Voxel %1 m)</translation>
    </message>
    <message>
        <source>coarse stage %1</source>
        <translation>Grobregistrierung %1</translation>
    </message>
    <message>
        <source>as asked</source>
        <translation>wie angefordert</translation>
    </message>
    <message>
        <source>%1 attempts, none valid</source>
        <translation>%1 Versuche, keiner gültig</translation>
    </message>
    <message>
        <source>%1 attempts, none valid; %2</source>
        <translation>%1 Versuche, keiner gültig; %2</translation>
    </message>
    <message>
        <source>after filtering, %1 source and %2 target points remain: too few to register</source>
        <translation>nach dem Filtern bleiben %1 Quell- und %2 Zielpunkte: zu wenige zum Registrieren</translation>
    </message>
    <message>
        <source>fine: %1</source>
        <translation>fein: %1</translation>
    </message>
    <message>
        <source>turned: the registration's placement fitted %1%; turned %2° about the target's %3 axis%4 it fits %5%, and that placement is the result</source>
        <translation>gedreht: die Platzierung der Registrierung passte zu %1 %; um %2° um die Achse %3 des Ziels gedreht%4 passt sie zu %5 %, und diese Platzierung ist das Ergebnis</translation>
    </message>
    <message>
        <source> (the last of its turns)</source>
        <translation> (die letzte ihrer Drehungen)</translation>
    </message>
    <message>
        <source>only %1% of the source lies within %2 mm of the target (%3% required)</source>
        <translation>nur %1 % der Quelle liegen innerhalb von %2 mm des Ziels (%3 % verlangt)</translation>
    </message>
    <message>
        <source>alike turned: turned %1° about the target's %2 axis the placement fits %3 (%4% against the result's %5%), so the fit cannot tell which is right (the object looks alike turned); check it against a view of the room</source>
        <translation>gedreht ähnlich: um %1° um die Achse %2 des Ziels gedreht passt die Platzierung %3 (%4 % gegenüber %5 % des Ergebnisses), daher kann die Anpassung nicht entscheiden, welche richtig ist (das Objekt sieht gedreht gleich aus); mit einer Ansicht des Raums prüfen</translation>
    </message>
    <message>
        <source>shifted: the registration's placement fitted %1%; moved by %2 m it fits %3%, and that placement is the result</source>
        <translation>verschoben: die Platzierung der Registrierung passte zu %1 %; um %2 m verschoben passt sie zu %3 %, und diese Platzierung ist das Ergebnis</translation>
    </message>
    <message>
        <source>alike shifted: moved by %1 m the placement fits %2 (%3% against the result's %4%), so the fit cannot tell which is right; check it against a view of the room</source>
        <translation>verschoben ähnlich: um %1 m verschoben passt die Platzierung %2 (%3 % gegenüber %4 % des Ergebnisses), daher kann die Anpassung nicht entscheiden, welche richtig ist; mit einer Ansicht des Raums prüfen</translation>
    </message>
    <message>
        <source>the %1 axis</source>
        <translation>der %1-Achse</translation>
    </message>
    <message>
        <source>doubtful: moved %1 m along %2 it would lie on the target %3% instead of %4%: the pose may have slid and stopped short</source>
        <translation>zweifelhaft: um %1 m entlang %2 verschoben läge sie zu %3 % statt %4 % auf dem Ziel: die Pose ist womöglich gerutscht und zu früh stehen geblieben</translation>
    </message>
    <message>
        <source>doubtful: the geometry barely holds the pose along %1 (%2% of the source faces that way): it may have slid along it (a corridor, a single wall, a floor)</source>
        <translation>zweifelhaft: die Geometrie hält die Pose entlang %1 kaum (%2 % der Quelle zeigen in diese Richtung): sie ist womöglich entlang gerutscht (ein Flur, eine einzelne Wand, ein Boden)</translation>
    </message>
    <message>
        <source>doubtful: the surfaces facing %1 lie off the target (%2% of the source faces that way, %3% of it on the target): the pose may have slid along them</source>
        <translation>zweifelhaft: die Flächen in Richtung %1 liegen neben dem Ziel (%2 % der Quelle zeigen in diese Richtung, %3 % davon auf dem Ziel): die Pose ist womöglich an ihnen entlang gerutscht</translation>
    </message>
    <message>
        <source>doubtful: along %1 the inliers keep %2% of what the source's surfaces offer, while %3% of the source lies on the target: the surfaces facing that way lie off it, as after a slide</source>
        <translation>zweifelhaft: entlang %1 behalten die Inlier %2 % dessen, was die Flächen der Quelle bieten, während %3 % der Quelle auf dem Ziel liegen: die Flächen in diese Richtung liegen daneben, wie nach einem Rutschen</translation>
    </message>
    <message>
        <source>%1 correspondences: at least 3 are needed</source>
        <translation>%1 Korrespondenzen: mindestens 3 sind nötig</translation>
    </message>
    <message>
        <source>max clique of %1: no consistent correspondences</source>
        <translation>größte Clique %1: keine konsistenten Korrespondenzen</translation>
    </message>
    <message>
        <source>max clique of %1 and %2 inliers: the coarse stage is unreliable</source>
        <translation>größte Clique %1 und %2 Inlier: die Grobregistrierung ist unzuverlässig</translation>
    </message>
    <message>
        <source>the clique search hit its time budget with a small clique (%1); a larger consistent set may exist</source>
        <translation>die Cliquensuche erreichte ihr Zeitbudget mit einer kleinen Clique (%1); eine größere konsistente Menge kann existieren</translation>
    </message>
    <message>
        <source>if the clouds overlap only in part, fitness counts the whole source; placed near the truth by hand, the fine stage alone (%1) may still register it</source>
        <translation>wenn sich die Wolken nur teilweise überlappen, zählt die Fitness die ganze Quelle; von Hand nahe der Wahrheit platziert, kann die Feinregistrierung allein (%1) sie noch registrieren</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AlignmentPanel</name>
    <message>
        <source>Double-click a point on the source, then the same point on the target; three or more pairs, spread out, fix the pose. View &gt; Side by side shows the two apart.</source>
        <translation>Doppelklicken Sie einen Punkt auf der Quelle, dann denselben Punkt auf dem Ziel; drei oder mehr gut verteilte Paare legen die Lage fest. Ansicht &gt; Nebeneinander zeigt beide getrennt.</translation>
    </message>
    <message>
        <source>#</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Residual (cm)</source>
        <translation>Restfehler (cm)</translation>
    </message>
    <message>
        <source>With scale</source>
        <translation>Mit Maßstab</translation>
    </message>
    <message>
        <source>Solve a similarity (for reconstructions of unknown scale) instead of a rigid transform</source>
        <translation>Eine Ähnlichkeitstransformation (für Rekonstruktionen unbekannten Maßstabs) statt einer starren lösen</translation>
    </message>
    <message>
        <source>Solve and apply</source>
        <translation>Lösen und anwenden</translation>
    </message>
    <message>
        <source>Remove last</source>
        <translation>Letztes entfernen</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keines)</translation>
    </message>
    <message>
        <source>Moves %1 onto %2 (as chosen in the Registration panel)</source>
        <translation>Bewegt %1 auf %2 (wie im Registrierungsbereich gewählt)</translation>
    </message>
    <message>
        <source>Pick at least three pairs (%1 so far).</source>
        <translation>Wählen Sie mindestens drei Paare (bisher %1).</translation>
    </message>
    <message>
        <source>Cannot solve: %1</source>
        <translation>Nicht lösbar: %1</translation>
    </message>
    <message numerus="yes">
        <source>Align by %n point pair(s)</source>
        <translation>
            <numerusform>Ausrichten an %n Punktpaar(en)</numerusform></translation>
    </message>
    <message>
        <source>Aligned by point pairs: %1</source>
        <translation>An Punktpaaren ausgerichtet: %1</translation>
    </message>
    <message>
        <source>Nudge</source>
        <translation>Verschieben</translation>
    </message>
    <message>
        <source>Move and turn with handles in the viewport</source>
        <translation>Mit Griffen in der Ansicht verschieben und drehen</translation>
    </message>
    <message>
        <source>Move with handles</source>
        <translation>Mit Griffen verschieben</translation>
    </message>
    <message>
        <source>Source, own frame (m)</source>
        <translation>Quelle, eigenes System (m)</translation>
    </message>
    <message>
        <source>Target, own frame (m)</source>
        <translation>Ziel, eigenes System (m)</translation>
    </message>
    <message>
        <source>Nudge the source (world axes: x right, y up, z towards the Front view; turns about the source's centre)</source>
        <translation>Quelle verschieben (Weltachsen: x rechts, y oben, z zur Vorderansicht; Drehung um die Mitte der Quelle)</translation>
    </message>
    <message>
        <source>Choose a source and a target in the Registration panel first</source>
        <translation>Zuerst Quelle und Ziel im Registrierungsbereich wählen</translation>
    </message>
    <message>
        <source>Next: double-click a point on the source (%1)</source>
        <translation>Als Nächstes: einen Punkt der Quelle doppelklicken (%1)</translation>
    </message>
    <message>
        <source>Next: double-click the same point on the target (%1)</source>
        <translation>Als Nächstes: denselben Punkt im Ziel doppelklicken (%1)</translation>
    </message>
    <message>
        <source>Fit at this pose: %L1 % of the source within 5 cm of the target, %L2 % within 2 cm, median %L3 cm (%L4 points)</source>
        <translation>Passung in dieser Lage: %L1 % der Quelle innerhalb 5 cm vom Ziel, %L2 % innerhalb 2 cm, Median %L3 cm (%L4 Punkte)</translation>
    </message>
    <message>
        <source>RMS of the pairs %L1 cm%2</source>
        <translation>RMS der Paare %L1 cm%2</translation>
    </message>
    <message>
        <source>, scale %L1</source>
        <translation>, Maßstab %L1</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AnswerGrid</name>
    <message>
        <source>Answer</source>
        <translation>Antwort</translation>
    </message>
    <message>
        <source>Not answered yet</source>
        <translation>Noch nicht beantwortet</translation>
    </message>
    <message>
        <source>%1, %2 (%3)</source>
        <translation>%1, %2 (%3)</translation>
    </message>
    <message>
        <source>replaced %1, %2 (%3)</source>
        <translation>ersetzte %1, %2 (%3)</translation>
    </message>
    <message>
        <source>%1 is not on this scale (%2 to %3)</source>
        <translation>%1 liegt nicht auf dieser Skala (%2 bis %3)</translation>
    </message>
    <message>
        <source>Answers are never deleted: type the right value to change it (the earlier one is kept as history)</source>
        <translation>Antworten werden nie gelöscht: Geben Sie den richtigen Wert ein, um sie zu ändern (der frühere bleibt im Verlauf)</translation>
    </message>
</context>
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
    <name>mrc::studio::ConvergencePlot</name>
    <message>
        <source>No fine stage</source>
        <translation>Keine Feinregistrierung</translation>
    </message>
    <message>
        <source>inliers (max %L1)</source>
        <translation>Inlier (max. %L1)</translation>
    </message>
    <message numerus="yes">
        <source>%n iteration(s)</source>
        <translation>
            <numerusform>%n Iteration(en)</numerusform></translation>
    </message>
    <message>
        <source>cost %L1 → %L2</source>
        <translation>Kosten %L1 → %L2</translation>
    </message>
</context>
<context>
    <name>mrc::studio::EvaluationDialog</name>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>exit status %1</source>
        <translation>Exit-Status %1</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>mrcompare did not start (%1); it belongs in the studio's folder</source>
        <translation>mrcompare ist nicht gestartet (%1); es gehört in den Ordner des Studios</translation>
    </message>
    <message>
        <source>a reconstruction (open one in the studio)</source>
        <translation>eine Rekonstruktion (im Studio öffnen)</translation>
    </message>
    <message>
        <source>the folder of images of the same views</source>
        <translation>den Ordner mit Bildern derselben Ansichten</translation>
    </message>
    <message>
        <source>an output folder</source>
        <translation>einen Ausgabeordner</translation>
    </message>
    <message>
        <source>Nothing was evaluated: give %1</source>
        <translation>Nichts wurde ausgewertet: %1 angeben</translation>
    </message>
    <message>
        <source>Nothing was evaluated: %1 cannot be written</source>
        <translation>Nichts wurde ausgewertet: %1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Rendering the viewpoints</source>
        <translation>Blickpunkte werden gerendert</translation>
    </message>
    <message>
        <source>Comparing with the images</source>
        <translation>Vergleich mit den Bildern</translation>
    </message>
    <message>
        <source>Measuring at the markers</source>
        <translation>Messung an den Markern</translation>
    </message>
    <message>
        <source>Visual consistency</source>
        <translation>Visuelle Übereinstimmung</translation>
    </message>
    <message>
        <source>Registration error at the markers</source>
        <translation>Registrierungsfehler an den Markern</translation>
    </message>
    <message>
        <source>Left out</source>
        <translation>Ausgelassen</translation>
    </message>
    <message>
        <source>Evaluated: the tables and pictures are in %1</source>
        <translation>Ausgewertet: die Tabellen und Bilder liegen in %1</translation>
    </message>
    <message>
        <source>Evaluate - MR-Compare Studio</source>
        <translation>Auswerten - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Reconstruction</source>
        <translation>Rekonstruktion</translation>
    </message>
    <message>
        <source>Viewpoints: cameras.txt</source>
        <translation>Blickpunkte: cameras.txt</translation>
    </message>
    <message>
        <source>Viewpoints: images.txt</source>
        <translation>Blickpunkte: images.txt</translation>
    </message>
    <message>
        <source>Output folder</source>
        <translation>Ausgabeordner</translation>
    </message>
    <message>
        <source>Marker size</source>
        <translation>Markergröße</translation>
    </message>
    <message>
        <source>Marker dictionary</source>
        <translation>Markerwörterbuch</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>Auswerten</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>the trajectory's camera (fx,fy,cx,cy) and image size (WIDTHxHEIGHT)</source>
        <translation>die Kamera der Trajektorie (fx,fy,cx,cy) und die Bildgröße (BREITExHÖHE)</translation>
    </message>
    <message>
        <source>Or a TUM trajectory</source>
        <translation>Oder eine TUM-Trajektorie</translation>
    </message>
    <message>
        <source>Its camera: fx,fy,cx,cy</source>
        <translation>Ihre Kamera: fx,fy,cx,cy</translation>
    </message>
    <message>
        <source>Its image size</source>
        <translation>Ihre Bildgröße</translation>
    </message>
    <message>
        <source>LPIPS model, ONNX (optional)</source>
        <translation>LPIPS-Modell, ONNX (optional)</translation>
    </message>
    <message>
        <source>the viewpoints (COLMAP cameras.txt and images.txt, a TUM trajectory, or the headset's viewpoints)</source>
        <translation>die Blickpunkte (COLMAP cameras.txt und images.txt, eine TUM-Trajektorie oder die Blickpunkte des Headsets)</translation>
    </message>
    <message>
        <source>the markers' camera (the headset's viewpoints bring their own)</source>
        <translation>die Kamera der Marker (die Blickpunkte des Headsets bringen ihre eigene mit)</translation>
    </message>
    <message>
        <source>Or the headset's viewpoints</source>
        <translation>Oder die Blickpunkte des Headsets</translation>
    </message>
    <message>
        <source>Images of the views (the headset's screenshots)</source>
        <translation>Bilder der Ansichten (die Screenshots des Headsets)</translation>
    </message>
    <message>
        <source>ArUco markers</source>
        <translation>ArUco-Marker</translation>
    </message>
    <message>
        <source>Marker camera</source>
        <translation>Markerkamera</translation>
    </message>
    <message>
        <source>Measure the registration error at the markers</source>
        <translation>Den Registrierungsfehler an den Markern messen</translation>
    </message>
    <message>
        <source>viewpoints.json (mrcompare-xr's viewpoint button)</source>
        <translation>viewpoints.json (Blickpunkt-Taste von mrcompare-xr)</translation>
    </message>
    <message>
        <source>DISTS model, ONNX (optional)</source>
        <translation>DISTS-Modell, ONNX (optional)</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ExperimenterConsole</name>
    <message>
        <source>Everything in this room is answered</source>
        <translation>In diesem Raum ist alles beantwortet</translation>
    </message>
    <message>
        <source>Saved: %1 %2 = %3</source>
        <translation>Gespeichert: %1 %2 = %3</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Typed: %1 (Enter stores it)</source>
        <translation>Eingegeben: %1 (Eingabetaste speichert)</translation>
    </message>
    <message>
        <source>Participant</source>
        <translation>Teilnehmer/in</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Questionnaire</source>
        <translation>Fragebogen</translation>
    </message>
    <message>
        <source>Next unanswered</source>
        <translation>Nächste offene Frage</translation>
    </message>
    <message>
        <source>in the simulator</source>
        <translation>im Simulator</translation>
    </message>
    <message>
        <source>Questionnaire in the headset</source>
        <translation>Fragebogen im Headset</translation>
    </message>
    <message>
        <source>Open or close the questionnaire panel in the headset</source>
        <translation>Das Fragebogenfeld im Headset öffnen oder schließen</translation>
    </message>
    <message>
        <source>%1 (room %2 of %3)</source>
        <translation>%1 (Raum %2 von %3)</translation>
    </message>
    <message>
        <source>Show %1</source>
        <translation>%1 zeigen</translation>
    </message>
    <message>
        <source>Order: %1</source>
        <translation>Reihenfolge: %1</translation>
    </message>
    <message>
        <source>End headset session</source>
        <translation>Headset-Sitzung beenden</translation>
    </message>
    <message>
        <source>Start headset session</source>
        <translation>Headset-Sitzung starten</translation>
    </message>
    <message>
        <source>No headset</source>
        <translation>Kein Headset</translation>
    </message>
    <message>
        <source>The headset shows nothing of this study now</source>
        <translation>Das Headset zeigt gerade nichts aus dieser Studie</translation>
    </message>
    <message>
        <source>The headset shows %1 (%2 in %3)</source>
        <translation>Das Headset zeigt %1 (%2 in %3)</translation>
    </message>
    <message>
        <source>The study cannot be read: %1</source>
        <translation>Die Studie kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Scale %1 to %2: %3</source>
        <translation>Skala %1 bis %2: %3</translation>
    </message>
    <message>
        <source>%1 of %2 answered in this room</source>
        <translation>%1 von %2 in diesem Raum beantwortet</translation>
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
        <source>Filtering %L1 splats...</source>
        <translation>%L1 Splats werden gefiltert...</translation>
    </message>
    <message>
        <source>Show the filters in the view</source>
        <translation>Filter in der Ansicht zeigen</translation>
    </message>
    <message>
        <source>Off: the reconstruction as captured. On: what the filters below remove is hidden, dimmed or shown in red.</source>
        <translation>Aus: die Rekonstruktion wie aufgenommen. An: was die Filter unten entfernen, wird ausgeblendet, abgedunkelt oder rot gezeigt.</translation>
    </message>
    <message>
        <source>Registration filters its source with the preset's defaults (the paper's: τ = median ρ, 10 m crop, density 0.2 m × 3) unless the Registration panel is set to use these.</source>
        <translation>Die Registrierung filtert ihre Quelle mit den Vorgaben des Presets (die des Artikels: τ = Median ρ, 10-m-Zuschnitt, Dichte 0,2 m × 3), sofern die Registrierungsleiste nicht diese hier verwenden soll.</translation>
    </message>
    <message>
        <source>%L1 × %L2 × %L3 m</source>
        <translation>%L1 × %L2 × %L3 m</translation>
    </message>
</context>
<context>
    <name>mrc::studio::HeadsetLauncher</name>
    <message>
        <source>Headset: mrcompare-xr did not start (%1)</source>
        <translation>Headset: mrcompare-xr ist nicht gestartet (%1)</translation>
    </message>
    <message>
        <source>the headset process crashed; the studio goes on</source>
        <translation>der Headset-Prozess ist abgestürzt; das Studio läuft weiter</translation>
    </message>
    <message>
        <source>the session ended</source>
        <translation>die Sitzung ist beendet</translation>
    </message>
    <message>
        <source>mrcompare-xr exited with status %1</source>
        <translation>mrcompare-xr endete mit Status %1</translation>
    </message>
    <message>
        <source>Headset: ended: %1</source>
        <translation>Headset: beendet: %1</translation>
    </message>
    <message>
        <source>Headset: mrcompare-xr is not installed beside the studio</source>
        <translation>Headset: mrcompare-xr ist nicht neben dem Studio installiert</translation>
    </message>
    <message>
        <source>Headset: looking for the runtime and the headset...</source>
        <translation>Headset: suche Laufzeitumgebung und Headset...</translation>
    </message>
    <message>
        <source>Headset: running (%1)</source>
        <translation>Headset: läuft (%1)</translation>
    </message>
    <message>
        <source>no line to the headset session (%1): it runs without one</source>
        <translation>keine Verbindung zur Headset-Sitzung (%1): sie läuft ohne</translation>
    </message>
    <message>
        <source>Headset: waiting for the headset (put it on)</source>
        <translation>Headset: warte auf das Headset (bitte aufsetzen)</translation>
    </message>
</context>
<context>
    <name>mrc::studio::MainWindow</name>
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
        <source>Picked: %1</source>
        <translation>Ausgewählt: %1</translation>
    </message>
    <message>
        <source>Reloading %1...</source>
        <translation>%1 wird neu geladen...</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>gültig</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>ungültig</translation>
    </message>
    <message>
        <source>Apply registration %1</source>
        <translation>Registrierung %1 anwenden</translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>MR-Compare projects (*.mrcproj)</source>
        <translation>MR-Compare-Projekte (*.mrcproj)</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <source>Select the asset to place first</source>
        <translation>Wählen Sie zuerst das zu platzierende Objekt</translation>
    </message>
    <message>
        <source>Import a transform</source>
        <translation>Transformation importieren</translation>
    </message>
    <message>
        <source>Transforms (*.json *.txt);;All files (*)</source>
        <translation>Transformationen (*.json *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;Import transform for the selected asset...</source>
        <translation>Transformation für das gewählte Objekt &amp;importieren...</translation>
    </message>
    <message>
        <source>Open &amp;project...</source>
        <translation>&amp;Projekt öffnen...</translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <source>Save project &amp;as...</source>
        <translation>Projekt speichern &amp;unter...</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>Manual alignment</source>
        <translation>Manuelle Ausrichtung</translation>
    </message>
    <message>
        <source>Registration</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <source>Import transform</source>
        <translation>Transformation importieren</translation>
    </message>
    <message>
        <source>Placed %1 by %2</source>
        <translation>%1 mit %2 platziert</translation>
    </message>
    <message>
        <source>Writing the report...</source>
        <translation>Bericht wird geschrieben...</translation>
    </message>
    <message>
        <source>Report: %1</source>
        <translation>Bericht: %1</translation>
    </message>
    <message>
        <source>Report written: %1%2</source>
        <translation>Bericht geschrieben: %1%2</translation>
    </message>
    <message>
        <source>Write the report</source>
        <translation>Bericht schreiben</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Export the transform</source>
        <translation>Transformation exportieren</translation>
    </message>
    <message>
        <source>Registration result (*.json)</source>
        <translation>Registrierungsergebnis (*.json)</translation>
    </message>
    <message>
        <source>Also write the source moved into the scan's frame (PLY)?</source>
        <translation>Auch die in den Rahmen des Scans bewegte Quelle schreiben (PLY)?</translation>
    </message>
    <message>
        <source>Exported: %1</source>
        <translation>Exportiert: %1</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n file(s)</source>
        <translation>
            <numerusform>%n Datei(en) exportiert</numerusform></translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>%1%2 — MR-Compare Studio</source>
        <translation>%1%2 — MR-Compare Studio</translation>
    </message>
    <message>
        <source>Saved the project %1</source>
        <translation>Projekt %1 gespeichert</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Error: a project opens into an empty window</source>
        <translation>Fehler: Ein Projekt öffnet sich nur in einem leeren Fenster</translation>
    </message>
    <message numerus="yes">
        <source>%n asset(s) of the project could not be opened; its registrations are left out.</source>
        <translation>
            <numerusform>%n Objekt(e) des Projekts konnten nicht geöffnet werden; seine Registrierungen fehlen.</numerusform></translation>
    </message>
    <message>
        <source>Opened the project %1</source>
        <translation>Projekt %1 geöffnet</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Recovered the session autosaved in %1; save it as a project to keep it.</source>
        <translation>Die in %1 automatisch gespeicherte Sitzung wurde wiederhergestellt; speichern Sie sie als Projekt, um sie zu behalten.</translation>
    </message>
    <message>
        <source>doubtful</source>
        <translation>zweifelhaft</translation>
    </message>
    <message>
        <source>Some files of this project now read into the world frame differently (units or up axis); their placements and registrations were converted to match.</source>
        <translation>Einige Dateien dieses Projekts werden jetzt anders in das Weltkoordinatensystem gelesen (Einheiten oder Hochachse); ihre Platzierungen und Registrierungen wurden entsprechend umgerechnet.</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Bereiche</translation>
    </message>
    <message>
        <source>Register</source>
        <translation>Registrieren</translation>
    </message>
    <message>
        <source>Register the chosen source to the chosen target (Registration panel)</source>
        <translation>Die gewählte Quelle auf das gewählte Ziel registrieren (Registrierungsbereich)</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <source>Write a PDF report of the selected (or last) registration</source>
        <translation>Einen PDF-Bericht der gewählten (oder letzten) Registrierung schreiben</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Bericht geschrieben nach %1</translation>
    </message>
    <message>
        <source>No PDF viewer could be started; the report is at %1</source>
        <translation>Kein PDF-Betrachter ließ sich starten; der Bericht liegt unter %1</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
    <message>
        <source>Removed %1 from the scene (Edit &gt; Undo brings it back)</source>
        <translation>%1 aus der Szene entfernt (Bearbeiten &gt; Rückgängig holt es zurück)</translation>
    </message>
    <message>
        <source>Put %1 back into the scene</source>
        <translation>%1 wieder in die Szene gesetzt</translation>
    </message>
    <message>
        <source>Register first: the report is of a registration</source>
        <translation>Zuerst registrieren: der Bericht gilt einer Registrierung</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>This session has changes that are in no project. Save them as a project?</source>
        <translation>Diese Sitzung hat Änderungen, die in keinem Projekt stehen. Als Projekt speichern?</translation>
    </message>
    <message>
        <source>Save the changes to %1?</source>
        <translation>Änderungen an %1 speichern?</translation>
    </message>
    <message>
        <source>No documentation viewer could be started; the documentation is in %1</source>
        <translation>Kein Betrachter für die Dokumentation ließ sich starten; sie liegt in %1</translation>
    </message>
    <message>
        <source>the source tree's docs/ folder</source>
        <translation>dem Ordner docs/ des Quellbaums</translation>
    </message>
    <message>
        <source>&amp;Documentation</source>
        <translation>&amp;Dokumentation</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>The studio: panels, registration, export</source>
        <translation>Das Studio: Bereiche, Registrierung, Export</translation>
    </message>
    <message>
        <source>World frame, units and up axes of every format</source>
        <translation>Weltkoordinaten, Einheiten und Hochachsen jedes Formats</translation>
    </message>
    <message>
        <source>The registration result document</source>
        <translation>Das Dokument des Registrierungsergebnisses</translation>
    </message>
    <message>
        <source>The registration report</source>
        <translation>Der Registrierungsbericht</translation>
    </message>
    <message>
        <source>Benchmarks and their figures</source>
        <translation>Benchmarks und ihre Zahlen</translation>
    </message>
    <message>
        <source>&lt;b&gt;MR-Compare Studio %1&lt;/b&gt;&lt;br&gt;Compare 3D reconstructions (3D Gaussian splats, meshes) with a scan of the room they came from: register them, inspect the result, export the transform for the headset.</source>
        <translation>&lt;b&gt;MR-Compare Studio %1&lt;/b&gt;&lt;br&gt;3D-Rekonstruktionen (3D-Gaussian-Splats, Netze) mit einem Scan des Raums vergleichen, aus dem sie stammen: registrieren, das Ergebnis prüfen, die Transformation für das Headset exportieren.</translation>
    </message>
    <message>
        <source>The documentation was not found beside the program.</source>
        <translation>Die Dokumentation wurde neben dem Programm nicht gefunden.</translation>
    </message>
    <message>
        <source>Command line: &lt;tt&gt;mrcompare --help&lt;/tt&gt;. Built with Qt %1, VTK, PCL, OpenCV and assimp.</source>
        <translation>Kommandozeile: &lt;tt&gt;mrcompare --help&lt;/tt&gt;. Gebaut mit Qt %1, VTK, PCL, OpenCV und assimp.</translation>
    </message>
    <message>
        <source>Point (%L1, %L2, %L3) m in the world frame</source>
        <translation>Punkt (%L1; %L2; %L3) m im Weltsystem</translation>
    </message>
    <message>
        <source>Filter change</source>
        <translation>Filteränderung</translation>
    </message>
    <message>
        <source>Stop headset</source>
        <translation>Headset beenden</translation>
    </message>
    <message>
        <source>Open in headset</source>
        <translation>Im Headset öffnen</translation>
    </message>
    <message>
        <source>End the headset session</source>
        <translation>Die Headset-Sitzung beenden</translation>
    </message>
    <message>
        <source>Show the registered reconstructions over the room in the headset, with the 3D Slider</source>
        <translation>Die registrierten Rekonstruktionen im Headset über dem Raum zeigen, mit dem 3D-Slider</translation>
    </message>
    <message>
        <source>Headset: ending the session...</source>
        <translation>Headset: beende die Sitzung...</translation>
    </message>
    <message>
        <source>Open a reconstruction and its scan, and register them, before opening the headset</source>
        <translation>Vor dem Headset eine Rekonstruktion und ihren Scan öffnen und registrieren</translation>
    </message>
    <message>
        <source>mrcompare-xr is not installed beside the studio (%1).</source>
        <translation>mrcompare-xr ist nicht neben dem Studio installiert (%1).</translation>
    </message>
    <message>
        <source>No OpenXR runtime is active. Runtimes that work: Meta Quest Link on Windows (with its developer runtime features and passthrough over Link on), WiVRn or Monado on Linux, SteamVR (without passthrough).

Open the session in MR-Compare's headset simulator instead?</source>
        <translation>Keine OpenXR-Laufzeitumgebung ist aktiv. Es funktionieren: Meta Quest Link unter Windows (mit eingeschalteten Entwickler-Laufzeitfunktionen und Passthrough über Link), WiVRn oder Monado unter Linux, SteamVR (ohne Passthrough).

Die Sitzung stattdessen im Headset-Simulator von MR-Compare öffnen?</translation>
    </message>
    <message>
        <source>Headset: no OpenXR runtime is active</source>
        <translation>Headset: keine OpenXR-Laufzeitumgebung ist aktiv</translation>
    </message>
    <message>
        <source>S&amp;tudy</source>
        <translation>S&amp;tudie</translation>
    </message>
    <message>
        <source>Study and &amp;experimenter console...</source>
        <translation>Studie und &amp;Versuchsleiterkonsole...</translation>
    </message>
    <message>
        <source>&amp;Evaluate against images of the room...</source>
        <translation>Mit Bildern des Raums &amp;auswerten...</translation>
    </message>
    <message>
        <source>Capture evaluation &amp;viewpoint</source>
        <translation>Auswertungs&amp;blickpunkt aufnehmen</translation>
    </message>
    <message>
        <source>Record the headset's view for the objective evaluation and show the room alone for a moment: take the headset's screenshot then (the right grip does the same)</source>
        <translation>Die Ansicht des Headsets für die objektive Auswertung aufnehmen und kurz nur den Raum zeigen: dann den Screenshot des Headsets aufnehmen (der rechte Griff tut dasselbe)</translation>
    </message>
    <message>
        <source>Headset: %1: the room alone for a moment - take the headset's screenshot now</source>
        <translation>Headset: %1: kurz nur der Raum - jetzt den Screenshot des Headsets aufnehmen</translation>
    </message>
    <message>
        <source>Headset: %1 recorded in %2</source>
        <translation>Headset: %1 in %2 gespeichert</translation>
    </message>
    <message>
        <source>Registration %1 (%2): %3, fitness %L4 %, RMSE %L5 cm, %L6 s</source>
        <translation>Registrierung %1 (%2): %3, Fitness %L4 %, RMSE %L5 cm, %L6 s</translation>
    </message>
    <message>
        <source>Headset: %1 recorded, but the head moved %L2 cm during it: take it again</source>
        <translation>Headset: %1 gespeichert, aber der Kopf bewegte sich dabei um %L2 cm: bitte wiederholen</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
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
    <message>
        <source>Source filters (the reconstruction)</source>
        <translation>Quellfilter (die Rekonstruktion)</translation>
    </message>
    <message>
        <source>Target filters (the scan)</source>
        <translation>Zielfilter (der Scan)</translation>
    </message>
    <message>
        <source>Features and matching</source>
        <translation>Merkmale und Zuordnung</translation>
    </message>
    <message>
        <source>Fine stage</source>
        <translation>Feinregistrierung</translation>
    </message>
    <message>
        <source>Sampling and verdict</source>
        <translation>Abtastung und Urteil</translation>
    </message>
    <message>
        <source>Use these filters</source>
        <translation>Diese Filter anwenden</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>automatisch</translation>
    </message>
    <message>
        <source>Crop radius</source>
        <translation>Zuschnittradius</translation>
    </message>
    <message>
        <source>Density cell</source>
        <translation>Dichtezelle</translation>
    </message>
    <message>
        <source>Density min points</source>
        <translation>Mindestpunkte je Dichtezelle</translation>
    </message>
    <message>
        <source>Tau</source>
        <translation>Tau (τ)</translation>
    </message>
    <message>
        <source>Min opacity</source>
        <translation>Mindestdeckkraft</translation>
    </message>
    <message>
        <source>Mesh surface samples</source>
        <translation>Oberflächenproben des Netzes</translation>
    </message>
    <message>
        <source>Density</source>
        <translation>Dichtefilter</translation>
    </message>
    <message>
        <source>Voxel</source>
        <translation>Voxel</translation>
    </message>
    <message>
        <source>Normal radius</source>
        <translation>Normalenradius</translation>
    </message>
    <message>
        <source>Fpfh radius</source>
        <translation>FPFH-Radius</translation>
    </message>
    <message>
        <source>Mutual</source>
        <translation>Gegenseitig</translation>
    </message>
    <message>
        <source>Min mutual matches</source>
        <translation>Mindestzahl gegenseitiger Zuordnungen</translation>
    </message>
    <message>
        <source>One way when unreliable</source>
        <translation>Einseitig, wenn unzuverlässig</translation>
    </message>
    <message>
        <source>Ratio</source>
        <translation>Verhältnistest</translation>
    </message>
    <message>
        <source>Max keypoints</source>
        <translation>Höchstzahl Schlüsselpunkte</translation>
    </message>
    <message>
        <source>Max correspondences</source>
        <translation>Höchstzahl Korrespondenzen</translation>
    </message>
    <message>
        <source>Noise bound</source>
        <translation>Rauschgrenze</translation>
    </message>
    <message>
        <source>Max clique time</source>
        <translation>Zeitbudget der Cliquensuche</translation>
    </message>
    <message>
        <source>Estimate scale</source>
        <translation>Maßstab schätzen</translation>
    </message>
    <message>
        <source>Min inliers</source>
        <translation>Mindestzahl Inlier</translation>
    </message>
    <message>
        <source>Compatibility</source>
        <translation>Verträglichkeit</translation>
    </message>
    <message>
        <source>Pivots</source>
        <translation>Pivots</translation>
    </message>
    <message>
        <source>Inlier threshold</source>
        <translation>Inlier-Schwelle</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <source>Inlier distance</source>
        <translation>Inlier-Abstand</translation>
    </message>
    <message>
        <source>Min sample distance</source>
        <translation>Mindestabstand der Stichprobe</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Max correspondence</source>
        <translation>Höchster Paarabstand</translation>
    </message>
    <message>
        <source>Voxel resolution</source>
        <translation>Voxelauflösung</translation>
    </message>
    <message>
        <source>Covariance neighbours</source>
        <translation>Nachbarn für die Kovarianz</translation>
    </message>
    <message>
        <source>Max iterations</source>
        <translation>Höchstzahl Iterationen</translation>
    </message>
    <message>
        <source>Fine voxel</source>
        <translation>Voxel der Feinstufe</translation>
    </message>
    <message>
        <source>Fitness distance</source>
        <translation>Fitness-Abstand</translation>
    </message>
    <message>
        <source>Shift search</source>
        <translation>Verschiebungssuche</translation>
    </message>
    <message>
        <source>Max profile shift</source>
        <translation>Höchste Profilverschiebung</translation>
    </message>
    <message>
        <source>Try turns</source>
        <translation>Drehungen prüfen</translation>
    </message>
    <message>
        <source>Min fitness</source>
        <translation>Mindest-Fitness</translation>
    </message>
    <message>
        <source>Verdict: the search for a better place</source>
        <translation>Urteil: Suche nach einer besseren Stelle</translation>
    </message>
    <message>
        <source>Verdict: turned placements</source>
        <translation>Urteil: gedrehte Lagen</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Hochachse</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Achsen</translation>
    </message>
    <message>
        <source>Unity axes</source>
        <translation>Unity-Achsen</translation>
    </message>
</context>
<context>
    <name>mrc::studio::PlanEditor</name>
    <message>
        <source>A room's project</source>
        <translation>Das Projekt eines Raums</translation>
    </message>
    <message>
        <source>MR-Compare projects (*.mrcproj)</source>
        <translation>MR-Compare-Projekte (*.mrcproj)</translation>
    </message>
    <message>
        <source>Order file</source>
        <translation>Reihenfolgedatei</translation>
    </message>
    <message>
        <source>CSV (*.csv *.txt)</source>
        <translation>CSV (*.csv *.txt)</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Conditions</source>
        <translation>Bedingungen</translation>
    </message>
    <message>
        <source>Rooms</source>
        <translation>Räume</translation>
    </message>
    <message>
        <source>Participants</source>
        <translation>Teilnehmende</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>Reihenfolge</translation>
    </message>
    <message>
        <source>Questionnaires</source>
        <translation>Fragebögen</translation>
    </message>
    <message>
        <source>the methods compared, comma-separated: splatfacto, mcmc, postshot</source>
        <translation>die verglichenen Verfahren, durch Kommas getrennt: splatfacto, mcmc, postshot</translation>
    </message>
    <message>
        <source>From the open project</source>
        <translation>Aus dem offenen Projekt</translation>
    </message>
    <message>
        <source>One condition per reconstruction of the open project, named after its file</source>
        <translation>Eine Bedingung je Rekonstruktion des offenen Projekts, nach ihrer Datei benannt</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Project (its assets are the conditions' reconstructions)</source>
        <translation>Projekt (seine Objekte sind die Rekonstruktionen der Bedingungen)</translation>
    </message>
    <message>
        <source>Add the open project</source>
        <translation>Offenes Projekt hinzufügen</translation>
    </message>
    <message>
        <source>Add a project...</source>
        <translation>Projekt hinzufügen...</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Latin square (the paper's)</source>
        <translation>Lateinisches Quadrat (wie in der Arbeit)</translation>
    </message>
    <message>
        <source>Williams design (balanced for carry-over)</source>
        <translation>Williams-Design (ausbalanciert für Übertragungseffekte)</translation>
    </message>
    <message>
        <source>From an order file</source>
        <translation>Aus einer Reihenfolgedatei</translation>
    </message>
    <message>
        <source>CSV: participant,room,conditions (names, or letters such as ABECD)</source>
        <translation>CSV: Teilnehmer,Raum,Bedingungen (Namen oder Buchstaben wie ABECD)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>Visual consistency (8 items, 7 points, per reconstruction)</source>
        <translation>Visuelle Übereinstimmung (8 Fragen, 7 Stufen, je Rekonstruktion)</translation>
    </message>
    <message>
        <source>Perceived alignment (4 items, 5 points, per reconstruction)</source>
        <translation>Wahrgenommene Ausrichtung (4 Fragen, 5 Stufen, je Rekonstruktion)</translation>
    </message>
    <message>
        <source>NASA-TLX after each room</source>
        <translation>NASA-TLX nach jedem Raum</translation>
    </message>
    <message>
        <source>with the 15 pairwise weights</source>
        <translation>mit den 15 Paarvergleichen</translation>
    </message>
    <message>
        <source>SSQ after each room (16 items, 0-3)</source>
        <translation>SSQ nach jedem Raum (16 Fragen, 0-3)</translation>
    </message>
    <message>
        <source>UMUX-LITE after each room</source>
        <translation>UMUX-LITE nach jedem Raum</translation>
    </message>
    <message>
        <source>The participant also rates the reconstructions in the headset (else the experimenter enters them)</source>
        <translation>Die Teilnehmenden bewerten die Rekonstruktionen auch im Headset (sonst gibt die Versuchsleitung sie ein)</translation>
    </message>
    <message>
        <source>Preview orders</source>
        <translation>Reihenfolgen anzeigen</translation>
    </message>
    <message>
        <source>Save as new study...</source>
        <translation>Als neue Studie speichern...</translation>
    </message>
    <message>
        <source>Apply to the open study</source>
        <translation>Auf die offene Studie anwenden</translation>
    </message>
    <message>
        <source>Participants already in the study keep their orders; new ones get the design's next orders</source>
        <translation>Teilnehmende in der Studie behalten ihre Reihenfolgen; neue erhalten die nächsten des Designs</translation>
    </message>
    <message>
        <source>Choose the order file</source>
        <translation>Wählen Sie die Reihenfolgedatei</translation>
    </message>
    <message>
        <source>Room %1</source>
        <translation>Raum %1</translation>
    </message>
</context>
<context>
    <name>mrc::studio::RegistrationPanel</name>
    <message>
        <source>Filtering</source>
        <translation>Filtern</translation>
    </message>
    <message>
        <source>Downsampling</source>
        <translation>Ausdünnen</translation>
    </message>
    <message>
        <source>Computing features</source>
        <translation>Merkmale berechnen</translation>
    </message>
    <message>
        <source>Matching</source>
        <translation>Zuordnen</translation>
    </message>
    <message>
        <source>Coarse alignment</source>
        <translation>Grobausrichtung</translation>
    </message>
    <message>
        <source>Fine alignment</source>
        <translation>Feinausrichtung</translation>
    </message>
    <message>
        <source>Residual map</source>
        <translation>Restfehlerkarte</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <source>Registration cancelled.</source>
        <translation>Registrierung abgebrochen.</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Registration failed: %1</source>
        <translation>Registrierung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>The reconstruction to move: splats, a mesh or points</source>
        <translation>Die zu bewegende Rekonstruktion: Splats, ein Netz oder Punkte</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>The scan of the room it is registered to</source>
        <translation>Der Scan des Raums, auf den registriert wird</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <source>Coarse</source>
        <translation>Grob</translation>
    </message>
    <message>
        <source>TLS-clique (TEASER++-style)</source>
        <translation>TLS-Clique (wie TEASER++)</translation>
    </message>
    <message>
        <source>TurboClique</source>
        <translation>TurboClique</translation>
    </message>
    <message>
        <source>RANSAC</source>
        <translation>RANSAC</translation>
    </message>
    <message>
        <source>FGR</source>
        <translation>FGR</translation>
    </message>
    <message>
        <source>None (start from the current pose)</source>
        <translation>Keine (von der aktuellen Lage aus)</translation>
    </message>
    <message>
        <source>Fine</source>
        <translation>Fein</translation>
    </message>
    <message>
        <source>VGICP</source>
        <translation>VGICP</translation>
    </message>
    <message>
        <source>GICP</source>
        <translation>GICP</translation>
    </message>
    <message>
        <source>ICP (point to point)</source>
        <translation>ICP (Punkt zu Punkt)</translation>
    </message>
    <message>
        <source>ICP (point to plane)</source>
        <translation>ICP (Punkt zu Ebene)</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Keine</translation>
    </message>
    <message>
        <source>Filter the source as the Filters panel shows</source>
        <translation>Die Quelle so filtern, wie der Filterbereich zeigt</translation>
    </message>
    <message>
        <source>On: crop, box, density, opacity and τ as set in the Filters panel. Off: the preset's source filters (the paper's: 10 m crop, 0.2 m / 3 density, τ at the median)</source>
        <translation>An: Zuschnitt, Quader, Dichte, Deckkraft und τ wie im Filterbereich. Aus: die Quellfilter der Voreinstellung (die des Artikels: 10 m Zuschnitt, Dichte 0,2 m / 3, τ beim Median)</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Run registration</source>
        <translation>Registrierung starten</translation>
    </message>
    <message>
        <source>Refine from here</source>
        <translation>Von hier verfeinern</translation>
    </message>
    <message>
        <source>Only the fine stage, starting from the source's current placement</source>
        <translation>Nur die Feinregistrierung, ab der aktuellen Platzierung der Quelle</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>#</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Fitness</source>
        <translation>Fitness</translation>
    </message>
    <message>
        <source>RMSE (cm)</source>
        <translation>RMSE (cm)</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Urteil</translation>
    </message>
    <message>
        <source>Display</source>
        <translation>Anzeige</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Lage</translation>
    </message>
    <message>
        <source>Before</source>
        <translation>Vorher</translation>
    </message>
    <message>
        <source>Final</source>
        <translation>Endgültig</translation>
    </message>
    <message>
        <source>Animate coarse ↔ final</source>
        <translation>Grob ↔ endgültig animieren</translation>
    </message>
    <message>
        <source>Contrasting colours (source orange, target blue)</source>
        <translation>Kontrastfarben (Quelle orange, Ziel blau)</translation>
    </message>
    <message>
        <source>Residual map up to</source>
        <translation>Restfehlerkarte bis</translation>
    </message>
    <message>
        <source>Correspondences</source>
        <translation>Korrespondenzen</translation>
    </message>
    <message>
        <source>Share of the correspondences drawn</source>
        <translation>Anteil der gezeichneten Korrespondenzen</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>Anchored to</source>
        <translation>Verankert an</translation>
    </message>
    <message>
        <source>Scan frame</source>
        <translation>Rahmen des Scans</translation>
    </message>
    <message>
        <source>Spatial anchor</source>
        <translation>Räumlicher Anker</translation>
    </message>
    <message>
        <source>Anchor name</source>
        <translation>Name des Ankers</translation>
    </message>
    <message>
        <source>Anchor UUID</source>
        <translation>UUID des Ankers</translation>
    </message>
    <message>
        <source>Export transform...</source>
        <translation>Transformation exportieren...</translation>
    </message>
    <message>
        <source>Report...</source>
        <translation>Bericht...</translation>
    </message>
    <message>
        <source>Align by point pairs...</source>
        <translation>An Punktpaaren ausrichten...</translation>
    </message>
    <message>
        <source>Open a reconstruction and a scan first.</source>
        <translation>Öffnen Sie zuerst eine Rekonstruktion und einen Scan.</translation>
    </message>
    <message>
        <source>Source and target are the same asset.</source>
        <translation>Quelle und Ziel sind dasselbe Objekt.</translation>
    </message>
    <message>
        <source>Registration parameters: %1</source>
        <translation>Registrierungsparameter: %1</translation>
    </message>
    <message>
        <source>Starting...</source>
        <translation>Startet...</translation>
    </message>
    <message>
        <source>Registering %1 to %2 (%3)</source>
        <translation>%1 wird auf %2 registriert (%3)</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>ungültig</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>gültig</translation>
    </message>
    <message>
        <source>valid, with warnings</source>
        <translation>gültig, mit Warnungen</translation>
    </message>
    <message>
        <source>No registration selected. Pick a source and a target and press Run.</source>
        <translation>Keine Registrierung gewählt. Wählen Sie Quelle und Ziel und starten Sie.</translation>
    </message>
    <message>
        <source>✘ Registration failed</source>
        <translation>✘ Registrierung fehlgeschlagen</translation>
    </message>
    <message>
        <source>⚠ Registered, with doubts</source>
        <translation>⚠ Registriert, mit Zweifeln</translation>
    </message>
    <message>
        <source>✔ Registered</source>
        <translation>✔ Registriert</translation>
    </message>
    <message>
        <source>3D Slider preview</source>
        <translation>3D-Slider-Vorschau</translation>
    </message>
    <message>
        <source>The target seen through a hemisphere in the source, as in the headset; drag the sphere's handles to move and size it</source>
        <translation>Das Ziel durch eine Halbkugel in der Quelle gesehen, wie im Headset; ziehen Sie an den Griffen der Kugel, um sie zu verschieben und zu skalieren</translation>
    </message>
    <message>
        <source>Inverted</source>
        <translation>Umgekehrt</translation>
    </message>
    <message>
        <source>to the nearest scan point</source>
        <translation>zum nächsten Scanpunkt</translation>
    </message>
    <message>
        <source>to the scan's local plane</source>
        <translation>zur lokalen Ebene des Scans</translation>
    </message>
    <message>
        <source>Nearest point: cloud-to-cloud distance (includes the scan's point spacing). Local plane: distance to the plane through the 8 nearest scan points</source>
        <translation>Nächster Punkt: Abstand Wolke zu Wolke (enthält den Punktabstand des Scans). Lokale Ebene: Abstand zur Ebene durch die 8 nächsten Scanpunkte</translation>
    </message>
    <message>
        <source>Residuals: %1</source>
        <translation>Restfehler: %1</translation>
    </message>
    <message>
        <source>max clique %L1 (exact)</source>
        <translation>größte Clique %L1 (exakt)</translation>
    </message>
    <message>
        <source>max clique %L1 (the exact search hit its time budget: the best found)</source>
        <translation>größte Clique %L1 (die exakte Suche erreichte ihr Zeitbudget: die beste gefundene)</translation>
    </message>
    <message>
        <source>Checking the result</source>
        <translation>Ergebnis wird geprüft</translation>
    </message>
    <message>
        <source>doubtful</source>
        <translation>zweifelhaft</translation>
    </message>
    <message>
        <source>⚠ Doubtful: the pose may be wrong</source>
        <translation>⚠ Zweifelhaft: die Lage kann falsch sein</translation>
    </message>
    <message>
        <source>The %L1 m radius crop left out %L2 of the source's %L3 points (%4 %)</source>
        <translation>Der Zuschnitt mit %L1 m Radius ließ %L2 der %L3 Quellpunkte weg (%4 %)</translation>
    </message>
    <message>
        <source>As placed (moved since)</source>
        <translation>Wie platziert (seitdem bewegt)</translation>
    </message>
    <message>
        <source>Fitness: %L1 % of the fine stage's sample within %L2 cm of the scan, RMSE %L3 cm</source>
        <translation>Fitness: %L1 % der Stichprobe der Feinregistrierung innerhalb %L2 cm vom Scan, RMSE %L3 cm</translation>
    </message>
    <message>
        <source>No result: no point of the fine stage's sample lies within %L1 cm of the scan</source>
        <translation>Kein Ergebnis: kein Punkt der Stichprobe liegt innerhalb %L1 cm vom Scan</translation>
    </message>
    <message>
        <source>Every source point: %L1 % within 1 cm, %L2 % within 2 cm, %L3 % within 5 cm (median %L4 cm)</source>
        <translation>Alle Quellpunkte: %L1 % innerhalb 1 cm, %L2 % innerhalb 2 cm, %L3 % innerhalb 5 cm (Median %L4 cm)</translation>
    </message>
    <message>
        <source>The median distance is beyond the fitness distance: the scan may be sparser than the source (LiDAR lines), or the pose off where the sample did not look</source>
        <translation>Der Median liegt über dem Fitness-Abstand: der Scan ist vielleicht dünner als die Quelle (LiDAR-Zeilen) oder die Lage dort falsch, wo die Stichprobe nicht hinsah</translation>
    </message>
    <message>
        <source>Measuring the clouds' scale</source>
        <translation>Maßstab der Punktwolken wird gemessen</translation>
    </message>
    <message>
        <source>auto: the paper's settings scaled to the data (a room keeps them); paper-realworld: the paper's settings for headset scans, never scaled; paper-replica: simulated scans; fast: coarser voxels; robust: larger noise bound and budgets</source>
        <translation>auto: die Einstellungen des Papers, an die Daten angepasst (ein Raum behält sie); paper-realworld: die Einstellungen des Papers für Headset-Scans, nie skaliert; paper-replica: simulierte Scans; fast: gröbere Voxel; robust: größere Rauschgrenze und Budgets</translation>
    </message>
    <message>
        <source>Keep these lengths</source>
        <translation>Diese Längen behalten</translation>
    </message>
    <message>
        <source>Put the selected run's lengths into the parameters, where they stay as set: later runs no longer scale them</source>
        <translation>Die Längen des gewählten Laufs in die Parameter übernehmen, wo sie fest bleiben: spätere Läufe skalieren sie nicht mehr</translation>
    </message>
    <message>
        <source>Attempt %1 (%2): %3, fitness %L4 %%5</source>
        <translation>Versuch %1 (%2): %3, Fitness %L4 %%5</translation>
    </message>
    <message>
        <source> — the result</source>
        <translation> — das Ergebnis</translation>
    </message>
    <message>
        <source>Scale: %1
Lengths used: voxel %L2 m, normals %L3 m, FPFH %L4 m, noise bound %L5 m, fine voxel %L6 m, fitness within %L7 m</source>
        <translation>Maßstab: %1
Verwendete Längen: Voxel %L2 m, Normalen %L3 m, FPFH %L4 m, Rauschgrenze %L5 m, Feinvoxel %L6 m, Fitness innerhalb %L7 m</translation>
    </message>
    <message>
        <source>as set</source>
        <translation>wie eingestellt</translation>
    </message>
    <message>
        <source>The lengths of run %1 are kept: %2</source>
        <translation>Die Längen von Lauf %1 werden behalten: %2</translation>
    </message>
    <message>
        <source>Done in %L1 s</source>
        <translation>Fertig in %L1 s</translation>
    </message>
    <message>
        <source>%1 in %L2 s · %L3 → %L4 source points, %L5 → %L6 scan points · %L7 correspondences, %L8 coarse inliers
rotation (w x y z) %L9 %L10 %L11 %L12 · translation %L13 %L14 %L15 m</source>
        <translation>%1 in %L2 s · %L3 → %L4 Quellpunkte, %L5 → %L6 Scanpunkte · %L7 Korrespondenzen, %L8 grobe Inlier
Rotation (w x y z) %L9 %L10 %L11 %L12 · Translation %L13 %L14 %L15 m</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ResidualHistogram</name>
    <message>
        <source>No residuals</source>
        <translation>Keine Restfehler</translation>
    </message>
    <message>
        <source>%L1 cm</source>
        <translation>%L1 cm</translation>
    </message>
    <message>
        <source>≥ %L1 cm</source>
        <translation>≥ %L1 cm</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ResultView</name>
    <message>
        <source>cm</source>
        <translation>cm</translation>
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
    <message>
        <source>Remove from the scene</source>
        <translation>Aus der Szene entfernen</translation>
    </message>
</context>
<context>
    <name>mrc::studio::StudyWindow</name>
    <message>
        <source>Open study</source>
        <translation>Studie öffnen</translation>
    </message>
    <message>
        <source>MR-Compare studies (*.mrcstudy)</source>
        <translation>MR-Compare-Studien (*.mrcstudy)</translation>
    </message>
    <message>
        <source>Export the study as CSV into</source>
        <translation>Die Studie als CSV exportieren nach</translation>
    </message>
    <message>
        <source>New study</source>
        <translation>Neue Studie</translation>
    </message>
    <message>
        <source>Study %1 - MR-Compare Studio</source>
        <translation>Studie %1 - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Study - MR-Compare Studio</source>
        <translation>Studie - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Study file: %1</source>
        <translation>Studiendatei: %1</translation>
    </message>
    <message>
        <source>No study open: plan one (and save it as a new study), or open one</source>
        <translation>Keine Studie offen: Planen Sie eine (und speichern Sie sie als neue Studie) oder öffnen Sie eine</translation>
    </message>
    <message>
        <source>Open study...</source>
        <translation>Studie öffnen...</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>CSV exportieren...</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Experimenter console</source>
        <translation>Versuchsleiterkonsole</translation>
    </message>
    <message>
        <source>The study was not opened: %1</source>
        <translation>Die Studie wurde nicht geöffnet: %1</translation>
    </message>
    <message>
        <source>Opened %1: %2 participants, %3 answers so far</source>
        <translation>%1 geöffnet: %2 Teilnehmende, bisher %3 Antworten</translation>
    </message>
    <message>
        <source>The study was not made: %1</source>
        <translation>Die Studie wurde nicht angelegt: %1</translation>
    </message>
    <message>
        <source>The plan was not changed: %1</source>
        <translation>Der Plan wurde nicht geändert: %1</translation>
    </message>
    <message>
        <source>The plan is changed: %1 participants</source>
        <translation>Der Plan ist geändert: %1 Teilnehmende</translation>
    </message>
    <message>
        <source>Exported %1 CSV files to %2</source>
        <translation>%1 CSV-Dateien nach %2 exportiert</translation>
    </message>
    <message>
        <source>Nothing was exported: %1</source>
        <translation>Nichts wurde exportiert: %1</translation>
    </message>
    <message>
        <source>Study report</source>
        <translation>Studienbericht</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report...</source>
        <translation>Bericht...</translation>
    </message>
    <message>
        <source>No report was written: %1</source>
        <translation>Es wurde kein Bericht geschrieben: %1</translation>
    </message>
    <message>
        <source>Report written: %1 (%2 of %3 models fitted%4; the page and its figures: %5)</source>
        <translation>Bericht geschrieben: %1 (%2 von %3 Modellen angepasst%4; die Seite und ihre Abbildungen: %5)</translation>
    </message>
    <message>
        <source>, simulated data</source>
        <translation>, simulierte Daten</translation>
    </message>
    <message>
        <source>Writing the study report...</source>
        <translation>Der Studienbericht wird geschrieben...</translation>
    </message>
</context>
<context>
    <name>mrc::studio::Units</name>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>cm</source>
        <translation>cm</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
</context>
</TS>