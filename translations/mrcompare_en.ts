<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en_US">
<context>
    <name>AssetFacts</name>
    <message>
        <source>metres</source>
        <translation>metres</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>centimetres</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>millimetres</translation>
    </message>
    <message>
        <source>inches</source>
        <translation>inches</translation>
    </message>
    <message>
        <source>feet</source>
        <translation>feet</translation>
    </message>
    <message>
        <source>format</source>
        <translation>format</translation>
    </message>
    <message>
        <source>3D Gaussian splats</source>
        <translation>3D Gaussian splats</translation>
    </message>
    <message>
        <source>triangle mesh</source>
        <translation>triangle mesh</translation>
    </message>
    <message>
        <source>point cloud</source>
        <translation>point cloud</translation>
    </message>
    <message>
        <source>read by the '%1' importer</source>
        <translation>read by the '%1' importer</translation>
    </message>
    <message>
        <source>file size</source>
        <translation>file size</translation>
    </message>
    <message>
        <source>%1; in memory %2</source>
        <translation>%1; in memory %2</translation>
    </message>
    <message>
        <source>splats</source>
        <translation>splats</translation>
    </message>
    <message>
        <source>vertices</source>
        <translation>vertices</translation>
    </message>
    <message>
        <source>points</source>
        <translation>points</translation>
    </message>
    <message>
        <source>faces</source>
        <translation>faces</translation>
    </message>
    <message numerus="yes">
        <source>%1; %n texture(s)</source>
        <translation>
            <numerusform>%1; %n texture</numerusform><numerusform>%1; %n textures</numerusform></translation>
    </message>
    <message>
        <source>, scaled to metres</source>
        <translation>, scaled to metres</translation>
    </message>
    <message>
        <source>; the file's up axis %1</source>
        <translation>; the file's up axis %1</translation>
    </message>
    <message>
        <source>units</source>
        <translation>units</translation>
    </message>
    <message>
        <source>up</source>
        <translation>up</translation>
    </message>
    <message>
        <source>+y, as in the file</source>
        <translation>+y, as in the file</translation>
    </message>
    <message>
        <source>the file's %1, turned to the world's +y</source>
        <translation>the file's %1, turned to the world's +y</translation>
    </message>
    <message>
        <source>bounds (m)</source>
        <translation>bounds (m)</translation>
    </message>
    <message>
        <source>bounds</source>
        <translation>bounds</translation>
    </message>
    <message>
        <source>size (m)</source>
        <translation>size (m)</translation>
    </message>
    <message>
        <source>size</source>
        <translation>size</translation>
    </message>
    <message>
        <source>normals</source>
        <translation>normals</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>yes</translation>
    </message>
    <message>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <source>colours</source>
        <translation>colours</translation>
    </message>
    <message>
        <source>scalar fields</source>
        <translation>scalar fields</translation>
    </message>
    <message>
        <source>SH degree</source>
        <translation>SH degree</translation>
    </message>
    <message>
        <source>2D Gaussians (surfels)</source>
        <translation>2D Gaussians (surfels)</translation>
    </message>
    <message>
        <source>antialiased</source>
        <translation>antialiased</translation>
    </message>
    <message>
        <source>axes</source>
        <translation>axes</translation>
    </message>
    <message>
        <source>mean opacity</source>
        <translation>mean opacity</translation>
    </message>
    <message>
        <source>anisotropy ρ</source>
        <translation>anisotropy ρ</translation>
    </message>
    <message>
        <source>min %1  median %2  max %3</source>
        <translation>min %1  median %2  max %3</translation>
    </message>
    <message>
        <source>log10 ρ histogram (half decades from %1 to %2)</source>
        <translation>log10 ρ histogram (half decades from %1 to %2)</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>warning: %1</translation>
    </message>
</context>
<context>
    <name>PipelineParameters</name>
    <message>
        <source>Apply the source filters below to the reconstruction</source>
        <translation>Apply the source filters below to the reconstruction</translation>
    </message>
    <message>
        <source>Keep source points within this distance of the crop centre (paper: 10 m)</source>
        <translation>Keep source points within this distance of the crop centre (paper: 10 m)</translation>
    </message>
    <message>
        <source>Cell size of the voxel-hash density filter on the source (paper: 0.2 m)</source>
        <translation>Cell size of the voxel-hash density filter on the source (paper: 0.2 m)</translation>
    </message>
    <message>
        <source>Keep a source point when its cell holds at least this many (paper: 3; 1 = off)</source>
        <translation>Keep a source point when its cell holds at least this many (paper: 3; 1 = off)</translation>
    </message>
    <message>
        <source>Anisotropy threshold: keep splats with min σ / max σ at most this; -1 = the median (paper's default)</source>
        <translation>Anisotropy threshold: keep splats with min σ / max σ at most this; -1 = the median (paper's default)</translation>
    </message>
    <message>
        <source>Keep splats at least this opaque (0 = off)</source>
        <translation>Keep splats at least this opaque (0 = off)</translation>
    </message>
    <message>
        <source>Meshes: register this many area-weighted samples of the surface (0 = the mesh's vertices)</source>
        <translation>Meshes: register this many area-weighted samples of the surface (0 = the mesh's vertices)</translation>
    </message>
    <message>
        <source>Apply the density filter to the scan (removes transient returns)</source>
        <translation>Apply the density filter to the scan (removes transient returns)</translation>
    </message>
    <message>
        <source>Cell size of the scan's density filter (paper: 0.2 m)</source>
        <translation>Cell size of the scan's density filter (paper: 0.2 m)</translation>
    </message>
    <message>
        <source>Keep a scan point when its cell holds at least this many (paper: 3)</source>
        <translation>Keep a scan point when its cell holds at least this many (paper: 3)</translation>
    </message>
    <message>
        <source>Voxel size both clouds are downsampled to for features (paper: 0.1 m)</source>
        <translation>Voxel size both clouds are downsampled to for features (paper: 0.1 m)</translation>
    </message>
    <message>
        <source>Radius of the normal estimation (paper: 0.4 m)</source>
        <translation>Radius of the normal estimation (paper: 0.4 m)</translation>
    </message>
    <message>
        <source>Radius of the FPFH descriptors (paper: 0.8 m)</source>
        <translation>Radius of the FPFH descriptors (paper: 0.8 m)</translation>
    </message>
    <message>
        <source>Keep only matches that are each other's nearest in feature space</source>
        <translation>Keep only matches that are each other's nearest in feature space</translation>
    </message>
    <message>
        <source>When mutual matching keeps fewer than this, every forward match is kept (sparse clouds)</source>
        <translation>When mutual matching keeps fewer than this, every forward match is kept (sparse clouds)</translation>
    </message>
    <message>
        <source>When the coarse stage finds too small a consistent set among the mutual matches, run it again on every forward match</source>
        <translation>When the coarse stage finds too small a consistent set among the mutual matches, run it again on every forward match</translation>
    </message>
    <message>
        <source>Lowe's ratio test threshold (1 = off; off by default: rooms are repetitive)</source>
        <translation>Lowe's ratio test threshold (1 = off; off by default: rooms are repetitive)</translation>
    </message>
    <message>
        <source>Keypoints per cloud at most: a larger room is downsampled more coarsely for features (0 = no limit)</source>
        <translation>Keypoints per cloud at most: a larger room is downsampled more coarsely for features (0 = no limit)</translation>
    </message>
    <message>
        <source>Keep at most this many correspondences, the best by descriptor distance</source>
        <translation>Keep at most this many correspondences, the best by descriptor distance</translation>
    </message>
    <message>
        <source>TLS-clique noise bound β: the largest error of an inlier correspondence (paper: 0.1 m)</source>
        <translation>TLS-clique noise bound β: the largest error of an inlier correspondence (paper: 0.1 m)</translation>
    </message>
    <message>
        <source>Time budget of the exact maximum-clique search; the heuristic clique otherwise</source>
        <translation>Time budget of the exact maximum-clique search; the heuristic clique otherwise</translation>
    </message>
    <message>
        <source>Estimate a scale too (for reconstructions of unknown scale)</source>
        <translation>Estimate a scale too (for reconstructions of unknown scale)</translation>
    </message>
    <message>
        <source>Fewer clique members than this: the coarse result is invalid</source>
        <translation>Fewer clique members than this: the coarse result is invalid</translation>
    </message>
    <message>
        <source>TurboClique: two matches are compatible when their lengths differ by less than this</source>
        <translation>TurboClique: two matches are compatible when their lengths differ by less than this</translation>
    </message>
    <message>
        <source>TurboClique: pivot edges by second-order compatibility</source>
        <translation>TurboClique: pivot edges by second-order compatibility</translation>
    </message>
    <message>
        <source>TurboClique: a match within this of a hypothesis is an inlier</source>
        <translation>TurboClique: a match within this of a hypothesis is an inlier</translation>
    </message>
    <message>
        <source>RANSAC iterations (paper: 200; robust preset 100 000)</source>
        <translation>RANSAC iterations (paper: 200; robust preset 100 000)</translation>
    </message>
    <message>
        <source>RANSAC correspondence distance (paper: 0.25 m)</source>
        <translation>RANSAC correspondence distance (paper: 0.25 m)</translation>
    </message>
    <message>
        <source>RANSAC: sampled points at least this far apart (paper: 0.05 m)</source>
        <translation>RANSAC: sampled points at least this far apart (paper: 0.05 m)</translation>
    </message>
    <message>
        <source>RANSAC random seed (same seed, same result)</source>
        <translation>RANSAC random seed (same seed, same result)</translation>
    </message>
    <message>
        <source>FGR iterations (FGR's default: 64)</source>
        <translation>FGR iterations (FGR's default: 64)</translation>
    </message>
    <message>
        <source>FGR: final scale of the Geman-McClure kernel</source>
        <translation>FGR: final scale of the Geman-McClure kernel</translation>
    </message>
    <message>
        <source>Fine stage: pairs farther apart than this are ignored (paper: 0.2 m)</source>
        <translation>Fine stage: pairs farther apart than this are ignored (paper: 0.2 m)</translation>
    </message>
    <message>
        <source>VGICP voxel size (paper: 0.3 m)</source>
        <translation>VGICP voxel size (paper: 0.3 m)</translation>
    </message>
    <message>
        <source>Neighbours for each point's covariance (GICP, VGICP)</source>
        <translation>Neighbours for each point's covariance (GICP, VGICP)</translation>
    </message>
    <message>
        <source>Fine stage iterations at most (paper: 300)</source>
        <translation>Fine stage iterations at most (paper: 300)</translation>
    </message>
    <message>
        <source>Both clouds are downsampled to this for the fine stage</source>
        <translation>Both clouds are downsampled to this for the fine stage</translation>
    </message>
    <message>
        <source>A source point within this of the scan counts as an inlier of the result</source>
        <translation>A source point within this of the scan counts as an inlier of the result</translation>
    </message>
    <message>
        <source>Verdict: how far the check for a better place shifts the result, each way</source>
        <translation>Verdict: how far the check for a better place shifts the result, each way</translation>
    </message>
    <message>
        <source>Verdict: how far a turned placement may move along each of the scan's axes to lay its profile over the scan's, each way</source>
        <translation>Verdict: how far a turned placement may move along each of the scan's axes to lay its profile over the scan's, each way</translation>
    </message>
    <message>
        <source>Verdict: also try the placement turned by each symmetry of a box-like room, and take one that fits clearly better (1 = on)</source>
        <translation>Verdict: also try the placement turned by each symmetry of a box-like room, and take one that fits clearly better (1 = on)</translation>
    </message>
    <message>
        <source>Below this share of inliers the result is invalid</source>
        <translation>Below this share of inliers the result is invalid</translation>
    </message>
    <message>
        <source>Length unit of the file's coordinates: auto (what the file states; otherwise metres, or millimetres when the model is over 100 units across, with a warning), m, cm, mm, in or ft</source>
        <translation>Length unit of the file's coordinates: auto (what the file states; otherwise metres, or millimetres when the model is over 100 units across, with a warning), m, cm, mm, in or ft</translation>
    </message>
    <message>
        <source>Axes the file's coordinates are in: auto (RUB for versions 3-4 as the specification says, RDF for older files), RUB or RDF; splats are converted to RDF</source>
        <translation>Axes the file's coordinates are in: auto (RUB for versions 3-4 as the specification says, RDF for older files), RUB or RDF; splats are converted to RDF</translation>
    </message>
    <message>
        <source>The points are in Unity's left-handed axes (as the headset app writes them): negate z into the right-handed frame</source>
        <translation>The points are in Unity's left-handed axes (as the headset app writes them): negate z into the right-handed frame</translation>
    </message>
    <message>
        <source>The file's axis that points up: auto (what the file or its format states, else a guess from a room's shape, else +y), or +x, -x, +y, -y, +z, -z</source>
        <translation>The file's axis that points up: auto (what the file or its format states, else a guess from a room's shape, else +y), or +x, -x, +y, -y, +z, -z</translation>
    </message>
</context>
<context>
    <name>ReadWarning</name>
    <message>
        <source>%1: the file states no unit and spans %2 units: taken as millimetres (set %3 to override)</source>
        <translation>%1: the file states no unit and spans %2 units: taken as millimetres (set %3 to override)</translation>
    </message>
    <message>
        <source>%1: texture '%2' could not be read; the material is shown untextured</source>
        <translation>%1: texture '%2' could not be read; the material is shown untextured</translation>
    </message>
    <message>
        <source>%1: skipped %2 faces that are not triangles</source>
        <translation>%1: skipped %2 faces that are not triangles</translation>
    </message>
    <message>
        <source>%1: dropped %2 faces with NaN or infinite vertices</source>
        <translation>%1: dropped %2 faces with NaN or infinite vertices</translation>
    </message>
    <message>
        <source>%1: material library not found; materials use the default grey</source>
        <translation>%1: material library not found; materials use the default grey</translation>
    </message>
    <message>
        <source>%1: texture '%2' could not be read</source>
        <translation>%1: texture '%2' could not be read</translation>
    </message>
    <message>
        <source>%1: skipped %2 faces with missing or out-of-range references</source>
        <translation>%1: skipped %2 faces with missing or out-of-range references</translation>
    </message>
    <message>
        <source>%1: skipped %2 degenerate triangles</source>
        <translation>%1: skipped %2 degenerate triangles</translation>
    </message>
    <message>
        <source>%1: ignored vertex properties: %2</source>
        <translation>%1: ignored vertex properties: %2</translation>
    </message>
    <message>
        <source>%1: splat %2: dropped %3 splats with NaN or infinite values (this is the first)</source>
        <translation>%1: splat %2: dropped %3 splats with NaN or infinite values (this is the first)</translation>
    </message>
    <message>
        <source>%1: splat %2: %3 splats had a zero rotation quaternion, replaced by identity (this is the first)</source>
        <translation>%1: splat %2: %3 splats had a zero rotation quaternion, replaced by identity (this is the first)</translation>
    </message>
    <message>
        <source>%1: %2 %3: dropped %4 points with NaN or infinite coordinates (this is the first)</source>
        <translation>%1: %2 %3: dropped %4 points with NaN or infinite coordinates (this is the first)</translation>
    </message>
    <message>
        <source>%1: %2 quaternions had an invalid tag (identity used)</source>
        <translation>%1: %2 quaternions had an invalid tag (identity used)</translation>
    </message>
    <message>
        <source>%1: header says %2 splats, sections hold %3</source>
        <translation>%1: header says %2 splats, sections hold %3</translation>
    </message>
    <message>
        <source>%1: SH degree 4 is kept only up to degree 3</source>
        <translation>%1: SH degree 4 is kept only up to degree 3</translation>
    </message>
    <message>
        <source>%1: %2 bytes after the splat data ignored (extension records)</source>
        <translation>%1: %2 bytes after the splat data ignored (extension records)</translation>
    </message>
    <message>
        <source>%1: %2 bytes after the splat data ignored</source>
        <translation>%1: %2 bytes after the splat data ignored</translation>
    </message>
    <message>
        <source>%1: byte %2: SPZ extension %3 (%4 bytes) not interpreted</source>
        <translation>%1: byte %2: SPZ extension %3 (%4 bytes) not interpreted</translation>
    </message>
    <message>
        <source>%1: byte %2: extra stream %3 ignored</source>
        <translation>%1: byte %2: extra stream %3 ignored</translation>
    </message>
    <message>
        <source>%1: %2 trailing bytes ignored</source>
        <translation>%1: %2 trailing bytes ignored</translation>
    </message>
    <message>
        <source>%1: dropped %2 points with NaN or infinite coordinates</source>
        <translation>%1: dropped %2 points with NaN or infinite coordinates</translation>
    </message>
    <message>
        <source>%1: up axis %2, %3</source>
        <translation>%1: up axis %2, %3</translation>
    </message>
</context>
<context>
    <name>RegistrationReport</name>
    <message>
        <source>Distance of each source point to the scan</source>
        <translation>Distance of each source point to the scan</translation>
    </message>
    <message>
        <source>cm</source>
        <translation>cm</translation>
    </message>
    <message>
        <source>points</source>
        <translation>points</translation>
    </message>
    <message>
        <source>distance to the nearest scan point, cm</source>
        <translation>distance to the nearest scan point, cm</translation>
    </message>
    <message>
        <source>the source or target file is not available: no pictures and no residual map</source>
        <translation>the source or target file is not available: no pictures and no residual map</translation>
    </message>
    <message>
        <source>Fine stage: cost</source>
        <translation>Fine stage: cost</translation>
    </message>
    <message>
        <source>Fine stage: inliers</source>
        <translation>Fine stage: inliers</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>iteration</translation>
    </message>
    <message>
        <source>cost</source>
        <translation>cost</translation>
    </message>
    <message>
        <source>inliers</source>
        <translation>inliers</translation>
    </message>
    <message>
        <source>no overlay or residual-map picture: %1</source>
        <translation>no overlay or residual-map picture: %1</translation>
    </message>
    <message>
        <source>Registration report</source>
        <translation>Registration report</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Note: %1</translation>
    </message>
    <message>
        <source>Doubtful: the pose may be wrong</source>
        <translation>Doubtful: the pose may be wrong</translation>
    </message>
    <message>
        <source>Registration failed</source>
        <translation>Registration failed</translation>
    </message>
    <message>
        <source>Registered, with doubts</source>
        <translation>Registered, with doubts</translation>
    </message>
    <message>
        <source>Registered</source>
        <translation>Registered</translation>
    </message>
    <message>
        <source>%1 % of the source within %2 cm of the scan, inlier RMSE %3 cm</source>
        <translation>%1 % of the source within %2 cm of the scan, inlier RMSE %3 cm</translation>
    </message>
    <message>
        <source>Residuals: %1 % within 1 cm, %2 % within 2 cm, %3 % within 5 cm; median %4 cm</source>
        <translation>Residuals: %1 % within 1 cm, %2 % within 2 cm, %3 % within 5 cm; median %4 cm</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>Inputs</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Target</translation>
    </message>
    <message>
        <source>read as %1, up %2 (%3)</source>
        <translation>read as %1, up %2 (%3)</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Points</translation>
    </message>
    <message>
        <source>%1 source (%2 after filters), %3 target (%4 after filters)</source>
        <translation>%1 source (%2 after filters), %3 target (%4 after filters)</translation>
    </message>
    <message>
        <source>Anchored to</source>
        <translation>Anchored to</translation>
    </message>
    <message>
        <source>%1 %2, up %3</source>
        <translation>%1 %2, up %3</translation>
    </message>
    <message>
        <source>Transform (source to target, metres)</source>
        <translation>Transform (source to target, metres)</translation>
    </message>
    <message>
        <source>Quaternion (w, x, y, z) %1; translation %2 m</source>
        <translation>Quaternion (w, x, y, z) %1; translation %2 m</translation>
    </message>
    <message>
        <source>; max clique %1 (exact)</source>
        <translation>; max clique %1 (exact)</translation>
    </message>
    <message>
        <source>; max clique %1 (the exact search hit its time budget: the best found)</source>
        <translation>; max clique %1 (the exact search hit its time budget: the best found)</translation>
    </message>
    <message>
        <source>Methods: coarse %1, fine %2; %3 correspondences, %4 coarse inliers%5.</source>
        <translation>Methods: coarse %1, fine %2; %3 correspondences, %4 coarse inliers%5.</translation>
    </message>
    <message>
        <source>Time:%1</source>
        <translation>Time:%1</translation>
    </message>
    <message>
        <source>Overlay: the registered source in orange, see-through, over the scan in blue; where they coincide the two mix</source>
        <translation>Overlay: the registered source in orange, see-through, over the scan in blue; where they coincide the two mix</translation>
    </message>
    <message>
        <source>Residuals and convergence</source>
        <translation>Residuals and convergence</translation>
    </message>
    <message>
        <source>Residual map: each source point by its distance to the nearest scan point (the scan in grey), on the scale below</source>
        <translation>Residual map: each source point by its distance to the nearest scan point (the scan in grey), on the scale below</translation>
    </message>
    <message>
        <source>Residual histogram; the last bar holds %1 cm and beyond</source>
        <translation>Residual histogram; the last bar holds %1 cm and beyond</translation>
    </message>
    <message>
        <source>Residual histogram (dashed: %1 cm); the last bar holds %2 cm and beyond</source>
        <translation>Residual histogram (dashed: %1 cm); the last bar holds %2 cm and beyond</translation>
    </message>
    <message>
        <source>Fine stage: cost and inliers per iteration</source>
        <translation>Fine stage: cost and inliers per iteration</translation>
    </message>
    <message>
        <source>No fine stage ran.</source>
        <translation>No fine stage ran.</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameters</translation>
    </message>
    <message>
        <source>The settings of the stages that ran (%1); the others' are in the result document.</source>
        <translation>The settings of the stages that ran (%1); the others' are in the result document.</translation>
    </message>
    <message>
        <source>methods not recorded</source>
        <translation>methods not recorded</translation>
    </message>
    <message>
        <source>auto (the median ρ: %1 used)</source>
        <translation>auto (the median ρ: %1 used)</translation>
    </message>
    <message>
        <source>auto (the median ρ)</source>
        <translation>auto (the median ρ)</translation>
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
        <translation>as the paper's</translation>
    </message>
    <message>
        <source>the paper's × %1</source>
        <translation>the paper's × %1</translation>
    </message>
    <message>
        <source>the paper's / %1</source>
        <translation>the paper's / %1</translation>
    </message>
    <message>
        <source>voxel %1 set: the other lengths × %2</source>
        <translation>voxel %1 set: the other lengths × %2</translation>
    </message>
    <message>
        <source>fixed: voxel %1 as the preset gives it</source>
        <translation>fixed: voxel %1 as the preset gives it</translation>
    </message>
    <message>
        <source>voxel %1 (%2), radii and distances %3 (set by the spacing)</source>
        <translation>voxel %1 (%2), radii and distances %3 (set by the spacing)</translation>
    </message>
    <message>
        <source>voxel %1 (%2), radii and distances %3 (set by the thickness)</source>
        <translation>voxel %1 (%2), radii and distances %3 (set by the thickness)</translation>
    </message>
    <message>
        <source>auto: median spacing %1 / %2, thickness %3 / %4, noise %5 / %6 (source / scan) → %7</source>
        <translation>auto: median spacing %1 / %2, thickness %3 / %4, noise %5 / %6 (source / scan) → %7</translation>
    </message>
    <message>
        <source>%1, fine stage GICP (sparse points)</source>
        <translation>%1, fine stage GICP (sparse points)</translation>
    </message>
    <message>
        <source>%1, fitness within %2 (set by the noise)</source>
        <translation>%1, fitness within %2 (set by the noise)</translation>
    </message>
</context>
<context>
    <name>Setting</name>
    <message>
        <source>the units option</source>
        <translation>Units under Import options</translation>
    </message>
    <message>
        <source>up=+y</source>
        <translation>Up +y under Import options</translation>
    </message>
    <message>
        <source>--voxel %1</source>
        <translation>Voxel %1 m</translation>
    </message>
    <message>
        <source>--density off</source>
        <translation>Density off under Target filters (the scan)</translation>
    </message>
    <message>
        <source>--radius</source>
        <translation>crop radius (Parameters)</translation>
    </message>
    <message>
        <source>--coarse tls</source>
        <translation>Coarse: TLS-clique</translation>
    </message>
    <message>
        <source>--coarse none --initial FILE</source>
        <translation>point pairs, then Refine from here</translation>
    </message>
    <message>
        <source>--retry</source>
        <translation>a retry</translation>
    </message>
    <message>
        <source>--coarse ransac</source>
        <translation>Coarse: RANSAC</translation>
    </message>
</context>
<context>
    <name>UpAxis</name>
    <message>
        <source>guessed from the shape: %1 m along %2 against %3 m and %4 m (a room lies flat); %5 keeps the file's axes</source>
        <translation>guessed from the shape: %1 m along %2 against %3 m and %4 m (a room lies flat); %5 keeps the file's axes</translation>
    </message>
    <message>
        <source>guessed from the normals: %1 % face a viewer looking along +z, as in a depth camera's frame (x right, y down, z forward); %2 keeps the file's axes</source>
        <translation>guessed from the normals: %1 % face a viewer looking along +z, as in a depth camera's frame (x right, y down, z forward); %2 keeps the file's axes</translation>
    </message>
    <message>
        <source>as chosen (up=%1)</source>
        <translation>as chosen (up=%1)</translation>
    </message>
    <message>
        <source>the file states %1</source>
        <translation>the file states %1</translation>
    </message>
    <message>
        <source>3DGS in COLMAP's camera axes (RDF): y points down</source>
        <translation>3DGS in COLMAP's camera axes (RDF): y points down</translation>
    </message>
    <message>
        <source>the format's axes (%1): y points up</source>
        <translation>the format's axes (%1): y points up</translation>
    </message>
    <message>
        <source>no statement: +y, as the world</source>
        <translation>no statement: +y, as the world</translation>
    </message>
    <message>
        <source>%1 (the format's convention says %2)</source>
        <translation>%1 (the format's convention says %2)</translation>
    </message>
    <message>
        <source>the format's convention: %1</source>
        <translation>the format's convention: %1</translation>
    </message>
</context>
<context>
    <name>Verdict</name>
    <message>
        <source>cancelled</source>
        <translation>cancelled</translation>
    </message>
    <message>
        <source>%1: %2 inliers: the coarse stage is unreliable</source>
        <translation>%1: %2 inliers: the coarse stage is unreliable</translation>
    </message>
    <message>
        <source>%1: at least 3 correspondences are needed</source>
        <translation>%1: at least 3 correspondences are needed</translation>
    </message>
    <message>
        <source>%1: no compatible pair of correspondences</source>
        <translation>%1: no compatible pair of correspondences</translation>
    </message>
    <message>
        <source>fine stage needs at least 3 points on each side</source>
        <translation>fine stage needs at least 3 points on each side</translation>
    </message>
    <message>
        <source>fine stage lost its correspondences (%1 within %2 m)</source>
        <translation>fine stage lost its correspondences (%1 within %2 m)</translation>
    </message>
    <message>
        <source>did not converge in %1 iterations (the result may still be good: see the fitness)</source>
        <translation>did not converge in %1 iterations (the result may still be good: see the fitness)</translation>
    </message>
    <message>
        <source>(%1, %2, %3)</source>
        <translation>(%1, %2, %3)</translation>
    </message>
    <message>
        <source>better, though not clearly</source>
        <translation>better, though not clearly</translation>
    </message>
    <message>
        <source>nearly as well</source>
        <translation>nearly as well</translation>
    </message>
    <message>
        <source>the density filter (cells of %1 m, 3 points) removed most points, as it does on sparse scans: %2</source>
        <translation>the density filter (cells of %1 m, 3 points) removed most points, as it does on sparse scans: %2</translation>
    </message>
    <message>
        <source>a larger %1, or check that the files hold the clouds you meant</source>
        <translation>a larger %1, or check that the files hold the clouds you meant</translation>
    </message>
    <message>
        <source>the fine stage alone needs a start near the truth: run with a coarse stage (%1), or place the source nearer first</source>
        <translation>the fine stage alone needs a start near the truth: run with a coarse stage (%1), or place the source nearer first</translation>
    </message>
    <message>
        <source>few feature matches; a larger voxel (%1), or %2</source>
        <translation>few feature matches; a larger voxel (%1), or %2</translation>
    </message>
    <message>
        <source>%1 or %2, %3, or %4 (which tries these); if the clouds overlap only in part, fitness counts the whole source</source>
        <translation>%1 or %2, %3, or %4 (which tries these); if the clouds overlap only in part, fitness counts the whole source</translation>
    </message>
    <message>
        <source>try: %1</source>
        <translation>try: %1</translation>
    </message>
    <message>
        <source>twice the scale (voxel %1 m)</source>
        <translation>twice the scale (voxel %1 m)</translation>
    </message>
    <message>
        <source>half the scale (voxel %1 m)</source>
        <translation>half the scale (voxel %1 m)</translation>
    </message>
    <message>
        <source>coarse stage %1</source>
        <translation>coarse stage %1</translation>
    </message>
    <message>
        <source>as asked</source>
        <translation>as asked</translation>
    </message>
    <message>
        <source>%1 attempts, none valid</source>
        <translation>%1 attempts, none valid</translation>
    </message>
    <message>
        <source>%1 attempts, none valid; %2</source>
        <translation>%1 attempts, none valid; %2</translation>
    </message>
    <message>
        <source>after filtering, %1 source and %2 target points remain: too few to register</source>
        <translation>after filtering, %1 source and %2 target points remain: too few to register</translation>
    </message>
    <message>
        <source>fine: %1</source>
        <translation>fine: %1</translation>
    </message>
    <message>
        <source>turned: the registration's placement fitted %1%; turned %2° about the target's %3 axis%4 it fits %5%, and that placement is the result</source>
        <translation>turned: the registration's placement fitted %1%; turned %2° about the target's %3 axis%4 it fits %5%, and that placement is the result</translation>
    </message>
    <message>
        <source> (the last of its turns)</source>
        <translation> (the last of its turns)</translation>
    </message>
    <message>
        <source>only %1% of the source lies within %2 mm of the target (%3% required)</source>
        <translation>only %1% of the source lies within %2 mm of the target (%3% required)</translation>
    </message>
    <message>
        <source>alike turned: turned %1° about the target's %2 axis the placement fits %3 (%4% against the result's %5%), so the fit cannot tell which is right (the object looks alike turned); check it against a view of the room</source>
        <translation>alike turned: turned %1° about the target's %2 axis the placement fits %3 (%4% against the result's %5%), so the fit cannot tell which is right (the object looks alike turned); check it against a view of the room</translation>
    </message>
    <message>
        <source>shifted: the registration's placement fitted %1%; moved by %2 m it fits %3%, and that placement is the result</source>
        <translation>shifted: the registration's placement fitted %1%; moved by %2 m it fits %3%, and that placement is the result</translation>
    </message>
    <message>
        <source>alike shifted: moved by %1 m the placement fits %2 (%3% against the result's %4%), so the fit cannot tell which is right; check it against a view of the room</source>
        <translation>alike shifted: moved by %1 m the placement fits %2 (%3% against the result's %4%), so the fit cannot tell which is right; check it against a view of the room</translation>
    </message>
    <message>
        <source>the %1 axis</source>
        <translation>the %1 axis</translation>
    </message>
    <message>
        <source>doubtful: moved %1 m along %2 it would lie on the target %3% instead of %4%: the pose may have slid and stopped short</source>
        <translation>doubtful: moved %1 m along %2 it would lie on the target %3% instead of %4%: the pose may have slid and stopped short</translation>
    </message>
    <message>
        <source>doubtful: the geometry barely holds the pose along %1 (%2% of the source faces that way): it may have slid along it (a corridor, a single wall, a floor)</source>
        <translation>doubtful: the geometry barely holds the pose along %1 (%2% of the source faces that way): it may have slid along it (a corridor, a single wall, a floor)</translation>
    </message>
    <message>
        <source>doubtful: the surfaces facing %1 lie off the target (%2% of the source faces that way, %3% of it on the target): the pose may have slid along them</source>
        <translation>doubtful: the surfaces facing %1 lie off the target (%2% of the source faces that way, %3% of it on the target): the pose may have slid along them</translation>
    </message>
    <message>
        <source>doubtful: along %1 the inliers keep %2% of what the source's surfaces offer, while %3% of the source lies on the target: the surfaces facing that way lie off it, as after a slide</source>
        <translation>doubtful: along %1 the inliers keep %2% of what the source's surfaces offer, while %3% of the source lies on the target: the surfaces facing that way lie off it, as after a slide</translation>
    </message>
    <message>
        <source>%1 correspondences: at least 3 are needed</source>
        <translation>%1 correspondences: at least 3 are needed</translation>
    </message>
    <message>
        <source>max clique of %1: no consistent correspondences</source>
        <translation>max clique of %1: no consistent correspondences</translation>
    </message>
    <message>
        <source>max clique of %1 and %2 inliers: the coarse stage is unreliable</source>
        <translation>max clique of %1 and %2 inliers: the coarse stage is unreliable</translation>
    </message>
    <message>
        <source>the clique search hit its time budget with a small clique (%1); a larger consistent set may exist</source>
        <translation>the clique search hit its time budget with a small clique (%1); a larger consistent set may exist</translation>
    </message>
    <message>
        <source>if the clouds overlap only in part, fitness counts the whole source; placed near the truth by hand, the fine stage alone (%1) may still register it</source>
        <translation>if the clouds overlap only in part, fitness counts the whole source; placed near the truth by hand, the fine stage alone (%1) may still register it</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AlignmentPanel</name>
    <message>
        <source>Double-click a point on the source, then the same point on the target; three or more pairs, spread out, fix the pose. View &gt; Side by side shows the two apart.</source>
        <translation>Double-click a point on the source, then the same point on the target; three or more pairs, spread out, fix the pose. View &gt; Side by side shows the two apart.</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Residual (cm)</source>
        <translation>Residual (cm)</translation>
    </message>
    <message>
        <source>With scale</source>
        <translation>With scale</translation>
    </message>
    <message>
        <source>Solve a similarity (for reconstructions of unknown scale) instead of a rigid transform</source>
        <translation>Solve a similarity (for reconstructions of unknown scale) instead of a rigid transform</translation>
    </message>
    <message>
        <source>Solve and apply</source>
        <translation>Solve and apply</translation>
    </message>
    <message>
        <source>Remove last</source>
        <translation>Remove last</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Clear</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Step</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(none)</translation>
    </message>
    <message>
        <source>Moves %1 onto %2 (as chosen in the Registration panel)</source>
        <translation>Moves %1 onto %2 (as chosen in the Registration panel)</translation>
    </message>
    <message>
        <source>Pick at least three pairs (%1 so far).</source>
        <translation>Pick at least three pairs (%1 so far).</translation>
    </message>
    <message>
        <source>Cannot solve: %1</source>
        <translation>Cannot solve: %1</translation>
    </message>
    <message numerus="yes">
        <source>Align by %n point pair(s)</source>
        <translation>
            <numerusform>Align by %n point pair</numerusform><numerusform>Align by %n point pairs</numerusform></translation>
    </message>
    <message>
        <source>Aligned by point pairs: %1</source>
        <translation>Aligned by point pairs: %1</translation>
    </message>
    <message>
        <source>Nudge</source>
        <translation>Nudge</translation>
    </message>
    <message>
        <source>Move and turn with handles in the viewport</source>
        <translation>Move and turn with handles in the viewport</translation>
    </message>
    <message>
        <source>Move with handles</source>
        <translation>Move with handles</translation>
    </message>
    <message>
        <source>Source, own frame (m)</source>
        <translation>Source, own frame (m)</translation>
    </message>
    <message>
        <source>Target, own frame (m)</source>
        <translation>Target, own frame (m)</translation>
    </message>
    <message>
        <source>Nudge the source (world axes: x right, y up, z towards the Front view; turns about the source's centre)</source>
        <translation>Nudge the source (world axes: x right, y up, z towards the Front view; turns about the source's centre)</translation>
    </message>
    <message>
        <source>Choose a source and a target in the Registration panel first</source>
        <translation>Choose a source and a target in the Registration panel first</translation>
    </message>
    <message>
        <source>Next: double-click a point on the source (%1)</source>
        <translation>Next: double-click a point on the source (%1)</translation>
    </message>
    <message>
        <source>Next: double-click the same point on the target (%1)</source>
        <translation>Next: double-click the same point on the target (%1)</translation>
    </message>
    <message>
        <source>Fit at this pose: %L1 % of the source within 5 cm of the target, %L2 % within 2 cm, median %L3 cm (%L4 points)</source>
        <translation>Fit at this pose: %L1 % of the source within 5 cm of the target, %L2 % within 2 cm, median %L3 cm (%L4 points)</translation>
    </message>
    <message>
        <source>RMS of the pairs %L1 cm%2</source>
        <translation>RMS of the pairs %L1 cm%2</translation>
    </message>
    <message>
        <source>, scale %L1</source>
        <translation>, scale %L1</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AnswerGrid</name>
    <message>
        <source>Answer</source>
        <translation>Answer</translation>
    </message>
    <message>
        <source>Not answered yet</source>
        <translation>Not answered yet</translation>
    </message>
    <message>
        <source>%1, %2 (%3)</source>
        <translation>%1, %2 (%3)</translation>
    </message>
    <message>
        <source>replaced %1, %2 (%3)</source>
        <translation>replaced %1, %2 (%3)</translation>
    </message>
    <message>
        <source>%1 is not on this scale (%2 to %3)</source>
        <translation>%1 is not on this scale (%2 to %3)</translation>
    </message>
    <message>
        <source>Answers are never deleted: type the right value to change it (the earlier one is kept as history)</source>
        <translation>Answers are never deleted: type the right value to change it (the earlier one is kept as history)</translation>
    </message>
</context>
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
    <name>mrc::studio::ConvergencePlot</name>
    <message>
        <source>No fine stage</source>
        <translation>No fine stage</translation>
    </message>
    <message>
        <source>inliers (max %L1)</source>
        <translation>inliers (max %L1)</translation>
    </message>
    <message numerus="yes">
        <source>%n iteration(s)</source>
        <translation>
            <numerusform>%n iteration</numerusform><numerusform>%n iterations</numerusform></translation>
    </message>
    <message>
        <source>cost %L1 → %L2</source>
        <translation>cost %L1 → %L2</translation>
    </message>
</context>
<context>
    <name>mrc::studio::EvaluationDialog</name>
    <message>
        <source>Browse...</source>
        <translation>Browse...</translation>
    </message>
    <message>
        <source>exit status %1</source>
        <translation>exit status %1</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 failed: %2</translation>
    </message>
    <message>
        <source>mrcompare did not start (%1); it belongs in the studio's folder</source>
        <translation>mrcompare did not start (%1); it belongs in the studio's folder</translation>
    </message>
    <message>
        <source>a reconstruction (open one in the studio)</source>
        <translation>a reconstruction (open one in the studio)</translation>
    </message>
    <message>
        <source>the folder of images of the same views</source>
        <translation>the folder of images of the same views</translation>
    </message>
    <message>
        <source>an output folder</source>
        <translation>an output folder</translation>
    </message>
    <message>
        <source>Nothing was evaluated: give %1</source>
        <translation>Nothing was evaluated: give %1</translation>
    </message>
    <message>
        <source>Nothing was evaluated: %1 cannot be written</source>
        <translation>Nothing was evaluated: %1 cannot be written</translation>
    </message>
    <message>
        <source>Rendering the viewpoints</source>
        <translation>Rendering the viewpoints</translation>
    </message>
    <message>
        <source>Comparing with the images</source>
        <translation>Comparing with the images</translation>
    </message>
    <message>
        <source>Measuring at the markers</source>
        <translation>Measuring at the markers</translation>
    </message>
    <message>
        <source>Visual consistency</source>
        <translation>Visual consistency</translation>
    </message>
    <message>
        <source>Registration error at the markers</source>
        <translation>Registration error at the markers</translation>
    </message>
    <message>
        <source>Left out</source>
        <translation>Left out</translation>
    </message>
    <message>
        <source>Evaluated: the tables and pictures are in %1</source>
        <translation>Evaluated: the tables and pictures are in %1</translation>
    </message>
    <message>
        <source>Evaluate - MR-Compare Studio</source>
        <translation>Evaluate - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Reconstruction</source>
        <translation>Reconstruction</translation>
    </message>
    <message>
        <source>Viewpoints: cameras.txt</source>
        <translation>Viewpoints: cameras.txt</translation>
    </message>
    <message>
        <source>Viewpoints: images.txt</source>
        <translation>Viewpoints: images.txt</translation>
    </message>
    <message>
        <source>Output folder</source>
        <translation>Output folder</translation>
    </message>
    <message>
        <source>Marker size</source>
        <translation>Marker size</translation>
    </message>
    <message>
        <source>Marker dictionary</source>
        <translation>Marker dictionary</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>Evaluate</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <source>the trajectory's camera (fx,fy,cx,cy) and image size (WIDTHxHEIGHT)</source>
        <translation>the trajectory's camera (fx,fy,cx,cy) and image size (WIDTHxHEIGHT)</translation>
    </message>
    <message>
        <source>Or a TUM trajectory</source>
        <translation>Or a TUM trajectory</translation>
    </message>
    <message>
        <source>Its camera: fx,fy,cx,cy</source>
        <translation>Its camera: fx,fy,cx,cy</translation>
    </message>
    <message>
        <source>Its image size</source>
        <translation>Its image size</translation>
    </message>
    <message>
        <source>LPIPS model, ONNX (optional)</source>
        <translation>LPIPS model, ONNX (optional)</translation>
    </message>
    <message>
        <source>the viewpoints (COLMAP cameras.txt and images.txt, a TUM trajectory, or the headset's viewpoints)</source>
        <translation>the viewpoints (COLMAP cameras.txt and images.txt, a TUM trajectory, or the headset's viewpoints)</translation>
    </message>
    <message>
        <source>the markers' camera (the headset's viewpoints bring their own)</source>
        <translation>the markers' camera (the headset's viewpoints bring their own)</translation>
    </message>
    <message>
        <source>Or the headset's viewpoints</source>
        <translation>Or the headset's viewpoints</translation>
    </message>
    <message>
        <source>Images of the views (the headset's screenshots)</source>
        <translation>Images of the views (the headset's screenshots)</translation>
    </message>
    <message>
        <source>ArUco markers</source>
        <translation>ArUco markers</translation>
    </message>
    <message>
        <source>Marker camera</source>
        <translation>Marker camera</translation>
    </message>
    <message>
        <source>Measure the registration error at the markers</source>
        <translation>Measure the registration error at the markers</translation>
    </message>
    <message>
        <source>viewpoints.json (mrcompare-xr's viewpoint button)</source>
        <translation>viewpoints.json (mrcompare-xr's viewpoint button)</translation>
    </message>
    <message>
        <source>DISTS model, ONNX (optional)</source>
        <translation>DISTS model, ONNX (optional)</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ExperimenterConsole</name>
    <message>
        <source>Everything in this room is answered</source>
        <translation>Everything in this room is answered</translation>
    </message>
    <message>
        <source>Saved: %1 %2 = %3</source>
        <translation>Saved: %1 %2 = %3</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Not saved: %1</translation>
    </message>
    <message>
        <source>Typed: %1 (Enter stores it)</source>
        <translation>Typed: %1 (Enter stores it)</translation>
    </message>
    <message>
        <source>Participant</source>
        <translation>Participant</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Room</translation>
    </message>
    <message>
        <source>Questionnaire</source>
        <translation>Questionnaire</translation>
    </message>
    <message>
        <source>Next unanswered</source>
        <translation>Next unanswered</translation>
    </message>
    <message>
        <source>in the simulator</source>
        <translation>in the simulator</translation>
    </message>
    <message>
        <source>Questionnaire in the headset</source>
        <translation>Questionnaire in the headset</translation>
    </message>
    <message>
        <source>Open or close the questionnaire panel in the headset</source>
        <translation>Open or close the questionnaire panel in the headset</translation>
    </message>
    <message>
        <source>%1 (room %2 of %3)</source>
        <translation>%1 (room %2 of %3)</translation>
    </message>
    <message>
        <source>Show %1</source>
        <translation>Show %1</translation>
    </message>
    <message>
        <source>Order: %1</source>
        <translation>Order: %1</translation>
    </message>
    <message>
        <source>End headset session</source>
        <translation>End headset session</translation>
    </message>
    <message>
        <source>Start headset session</source>
        <translation>Start headset session</translation>
    </message>
    <message>
        <source>No headset</source>
        <translation>No headset</translation>
    </message>
    <message>
        <source>The headset shows nothing of this study now</source>
        <translation>The headset shows nothing of this study now</translation>
    </message>
    <message>
        <source>The headset shows %1 (%2 in %3)</source>
        <translation>The headset shows %1 (%2 in %3)</translation>
    </message>
    <message>
        <source>The study cannot be read: %1</source>
        <translation>The study cannot be read: %1</translation>
    </message>
    <message>
        <source>Scale %1 to %2: %3</source>
        <translation>Scale %1 to %2: %3</translation>
    </message>
    <message>
        <source>%1 of %2 answered in this room</source>
        <translation>%1 of %2 answered in this room</translation>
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
        <source>Filtering %L1 splats...</source>
        <translation>Filtering %L1 splats...</translation>
    </message>
    <message>
        <source>Show the filters in the view</source>
        <translation>Show the filters in the view</translation>
    </message>
    <message>
        <source>Off: the reconstruction as captured. On: what the filters below remove is hidden, dimmed or shown in red.</source>
        <translation>Off: the reconstruction as captured. On: what the filters below remove is hidden, dimmed or shown in red.</translation>
    </message>
    <message>
        <source>Registration filters its source with the preset's defaults (the paper's: τ = median ρ, 10 m crop, density 0.2 m × 3) unless the Registration panel is set to use these.</source>
        <translation>Registration filters its source with the preset's defaults (the paper's: τ = median ρ, 10 m crop, density 0.2 m × 3) unless the Registration panel is set to use these.</translation>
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
        <translation>Headset: mrcompare-xr did not start (%1)</translation>
    </message>
    <message>
        <source>the headset process crashed; the studio goes on</source>
        <translation>the headset process crashed; the studio goes on</translation>
    </message>
    <message>
        <source>the session ended</source>
        <translation>the session ended</translation>
    </message>
    <message>
        <source>mrcompare-xr exited with status %1</source>
        <translation>mrcompare-xr exited with status %1</translation>
    </message>
    <message>
        <source>Headset: ended: %1</source>
        <translation>Headset: ended: %1</translation>
    </message>
    <message>
        <source>Headset: mrcompare-xr is not installed beside the studio</source>
        <translation>Headset: mrcompare-xr is not installed beside the studio</translation>
    </message>
    <message>
        <source>Headset: looking for the runtime and the headset...</source>
        <translation>Headset: looking for the runtime and the headset...</translation>
    </message>
    <message>
        <source>Headset: running (%1)</source>
        <translation>Headset: running (%1)</translation>
    </message>
    <message>
        <source>no line to the headset session (%1): it runs without one</source>
        <translation>no line to the headset session (%1): it runs without one</translation>
    </message>
    <message>
        <source>Headset: waiting for the headset (put it on)</source>
        <translation>Headset: waiting for the headset (put it on)</translation>
    </message>
</context>
<context>
    <name>mrc::studio::MainWindow</name>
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
            <numerusform>Opened %n file</numerusform><numerusform>Opened %n files</numerusform></translation>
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
            <numerusform>Loading %n file...</numerusform><numerusform>Loading %n files...</numerusform></translation>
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
        <source>Picked: %1</source>
        <translation>Picked: %1</translation>
    </message>
    <message>
        <source>Reloading %1...</source>
        <translation>Reloading %1...</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>valid</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>invalid</translation>
    </message>
    <message>
        <source>Apply registration %1</source>
        <translation>Apply registration %1</translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation>Open a project</translation>
    </message>
    <message>
        <source>MR-Compare projects (*.mrcproj)</source>
        <translation>MR-Compare projects (*.mrcproj)</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Save the project</translation>
    </message>
    <message>
        <source>Select the asset to place first</source>
        <translation>Select the asset to place first</translation>
    </message>
    <message>
        <source>Import a transform</source>
        <translation>Import a transform</translation>
    </message>
    <message>
        <source>Transforms (*.json *.txt);;All files (*)</source>
        <translation>Transforms (*.json *.txt);;All files (*)</translation>
    </message>
    <message>
        <source>&amp;Import transform for the selected asset...</source>
        <translation>&amp;Import transform for the selected asset...</translation>
    </message>
    <message>
        <source>Open &amp;project...</source>
        <translation>Open &amp;project...</translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation>&amp;Save project</translation>
    </message>
    <message>
        <source>Save project &amp;as...</source>
        <translation>Save project &amp;as...</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Edit</translation>
    </message>
    <message>
        <source>Manual alignment</source>
        <translation>Manual alignment</translation>
    </message>
    <message>
        <source>Registration</source>
        <translation>Registration</translation>
    </message>
    <message>
        <source>Import transform</source>
        <translation>Import transform</translation>
    </message>
    <message>
        <source>Placed %1 by %2</source>
        <translation>Placed %1 by %2</translation>
    </message>
    <message>
        <source>Writing the report...</source>
        <translation>Writing the report...</translation>
    </message>
    <message>
        <source>Report: %1</source>
        <translation>Report: %1</translation>
    </message>
    <message>
        <source>Report written: %1%2</source>
        <translation>Report written: %1%2</translation>
    </message>
    <message>
        <source>Write the report</source>
        <translation>Write the report</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Export the transform</source>
        <translation>Export the transform</translation>
    </message>
    <message>
        <source>Registration result (*.json)</source>
        <translation>Registration result (*.json)</translation>
    </message>
    <message>
        <source>Also write the source moved into the scan's frame (PLY)?</source>
        <translation>Also write the source moved into the scan's frame (PLY)?</translation>
    </message>
    <message>
        <source>Exported: %1</source>
        <translation>Exported: %1</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n file(s)</source>
        <translation>
            <numerusform>Exported %n file</numerusform><numerusform>Exported %n files</numerusform></translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Untitled</translation>
    </message>
    <message>
        <source>%1%2 — MR-Compare Studio</source>
        <translation>%1%2 — MR-Compare Studio</translation>
    </message>
    <message>
        <source>Saved the project %1</source>
        <translation>Saved the project %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <source>Error: a project opens into an empty window</source>
        <translation>Error: a project opens into an empty window</translation>
    </message>
    <message numerus="yes">
        <source>%n asset(s) of the project could not be opened; its registrations are left out.</source>
        <translation>
            <numerusform>%n asset of the project could not be opened; its registrations are left out.</numerusform><numerusform>%n assets of the project could not be opened; its registrations are left out.</numerusform></translation>
    </message>
    <message>
        <source>Opened the project %1</source>
        <translation>Opened the project %1</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Autosave failed: %1</translation>
    </message>
    <message>
        <source>Recovered the session autosaved in %1; save it as a project to keep it.</source>
        <translation>Recovered the session autosaved in %1; save it as a project to keep it.</translation>
    </message>
    <message>
        <source>doubtful</source>
        <translation>doubtful</translation>
    </message>
    <message>
        <source>Some files of this project now read into the world frame differently (units or up axis); their placements and registrations were converted to match.</source>
        <translation>Some files of this project now read into the world frame differently (units or up axis); their placements and registrations were converted to match.</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>Main toolbar</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Panels</translation>
    </message>
    <message>
        <source>Register</source>
        <translation>Register</translation>
    </message>
    <message>
        <source>Register the chosen source to the chosen target (Registration panel)</source>
        <translation>Register the chosen source to the chosen target (Registration panel)</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Report</translation>
    </message>
    <message>
        <source>Write a PDF report of the selected (or last) registration</source>
        <translation>Write a PDF report of the selected (or last) registration</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Report written to %1</translation>
    </message>
    <message>
        <source>No PDF viewer could be started; the report is at %1</source>
        <translation>No PDF viewer could be started; the report is at %1</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>Remove %1</translation>
    </message>
    <message>
        <source>Removed %1 from the scene (Edit &gt; Undo brings it back)</source>
        <translation>Removed %1 from the scene (Edit &gt; Undo brings it back)</translation>
    </message>
    <message>
        <source>Put %1 back into the scene</source>
        <translation>Put %1 back into the scene</translation>
    </message>
    <message>
        <source>Register first: the report is of a registration</source>
        <translation>Register first: the report is of a registration</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Unsaved changes</translation>
    </message>
    <message>
        <source>This session has changes that are in no project. Save them as a project?</source>
        <translation>This session has changes that are in no project. Save them as a project?</translation>
    </message>
    <message>
        <source>Save the changes to %1?</source>
        <translation>Save the changes to %1?</translation>
    </message>
    <message>
        <source>No documentation viewer could be started; the documentation is in %1</source>
        <translation>No documentation viewer could be started; the documentation is in %1</translation>
    </message>
    <message>
        <source>the source tree's docs/ folder</source>
        <translation>the source tree's docs/ folder</translation>
    </message>
    <message>
        <source>&amp;Documentation</source>
        <translation>&amp;Documentation</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>The studio: panels, registration, export</source>
        <translation>The studio: panels, registration, export</translation>
    </message>
    <message>
        <source>World frame, units and up axes of every format</source>
        <translation>World frame, units and up axes of every format</translation>
    </message>
    <message>
        <source>The registration result document</source>
        <translation>The registration result document</translation>
    </message>
    <message>
        <source>The registration report</source>
        <translation>The registration report</translation>
    </message>
    <message>
        <source>Benchmarks and their figures</source>
        <translation>Benchmarks and their figures</translation>
    </message>
    <message>
        <source>&lt;b&gt;MR-Compare Studio %1&lt;/b&gt;&lt;br&gt;Compare 3D reconstructions (3D Gaussian splats, meshes) with a scan of the room they came from: register them, inspect the result, export the transform for the headset.</source>
        <translation>&lt;b&gt;MR-Compare Studio %1&lt;/b&gt;&lt;br&gt;Compare 3D reconstructions (3D Gaussian splats, meshes) with a scan of the room they came from: register them, inspect the result, export the transform for the headset.</translation>
    </message>
    <message>
        <source>The documentation was not found beside the program.</source>
        <translation>The documentation was not found beside the program.</translation>
    </message>
    <message>
        <source>Command line: &lt;tt&gt;mrcompare --help&lt;/tt&gt;. Built with Qt %1, VTK, PCL, OpenCV and assimp.</source>
        <translation>Command line: &lt;tt&gt;mrcompare --help&lt;/tt&gt;. Built with Qt %1, VTK, PCL, OpenCV and assimp.</translation>
    </message>
    <message>
        <source>Point (%L1, %L2, %L3) m in the world frame</source>
        <translation>Point (%L1, %L2, %L3) m in the world frame</translation>
    </message>
    <message>
        <source>Filter change</source>
        <translation>Filter change</translation>
    </message>
    <message>
        <source>Stop headset</source>
        <translation>Stop headset</translation>
    </message>
    <message>
        <source>Open in headset</source>
        <translation>Open in headset</translation>
    </message>
    <message>
        <source>End the headset session</source>
        <translation>End the headset session</translation>
    </message>
    <message>
        <source>Show the registered reconstructions over the room in the headset, with the 3D Slider</source>
        <translation>Show the registered reconstructions over the room in the headset, with the 3D Slider</translation>
    </message>
    <message>
        <source>Headset: ending the session...</source>
        <translation>Headset: ending the session...</translation>
    </message>
    <message>
        <source>Open a reconstruction and its scan, and register them, before opening the headset</source>
        <translation>Open a reconstruction and its scan, and register them, before opening the headset</translation>
    </message>
    <message>
        <source>mrcompare-xr is not installed beside the studio (%1).</source>
        <translation>mrcompare-xr is not installed beside the studio (%1).</translation>
    </message>
    <message>
        <source>No OpenXR runtime is active. Runtimes that work: Meta Quest Link on Windows (with its developer runtime features and passthrough over Link on), WiVRn or Monado on Linux, SteamVR (without passthrough).

Open the session in MR-Compare's headset simulator instead?</source>
        <translation>No OpenXR runtime is active. Runtimes that work: Meta Quest Link on Windows (with its developer runtime features and passthrough over Link on), WiVRn or Monado on Linux, SteamVR (without passthrough).

Open the session in MR-Compare's headset simulator instead?</translation>
    </message>
    <message>
        <source>Headset: no OpenXR runtime is active</source>
        <translation>Headset: no OpenXR runtime is active</translation>
    </message>
    <message>
        <source>S&amp;tudy</source>
        <translation>S&amp;tudy</translation>
    </message>
    <message>
        <source>Study and &amp;experimenter console...</source>
        <translation>Study and &amp;experimenter console...</translation>
    </message>
    <message>
        <source>&amp;Evaluate against images of the room...</source>
        <translation>&amp;Evaluate against images of the room...</translation>
    </message>
    <message>
        <source>Capture evaluation &amp;viewpoint</source>
        <translation>Capture evaluation &amp;viewpoint</translation>
    </message>
    <message>
        <source>Record the headset's view for the objective evaluation and show the room alone for a moment: take the headset's screenshot then (the right grip does the same)</source>
        <translation>Record the headset's view for the objective evaluation and show the room alone for a moment: take the headset's screenshot then (the right grip does the same)</translation>
    </message>
    <message>
        <source>Headset: %1: the room alone for a moment - take the headset's screenshot now</source>
        <translation>Headset: %1: the room alone for a moment - take the headset's screenshot now</translation>
    </message>
    <message>
        <source>Headset: %1 recorded in %2</source>
        <translation>Headset: %1 recorded in %2</translation>
    </message>
    <message>
        <source>Registration %1 (%2): %3, fitness %L4 %, RMSE %L5 cm, %L6 s</source>
        <translation>Registration %1 (%2): %3, fitness %L4 %, RMSE %L5 cm, %L6 s</translation>
    </message>
    <message>
        <source>Headset: %1 recorded, but the head moved %L2 cm during it: take it again</source>
        <translation>Headset: %1 recorded, but the head moved %L2 cm during it: take it again</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Undo</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Redo</translation>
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
    <message>
        <source>Source filters (the reconstruction)</source>
        <translation>Source filters (the reconstruction)</translation>
    </message>
    <message>
        <source>Target filters (the scan)</source>
        <translation>Target filters (the scan)</translation>
    </message>
    <message>
        <source>Features and matching</source>
        <translation>Features and matching</translation>
    </message>
    <message>
        <source>Fine stage</source>
        <translation>Fine stage</translation>
    </message>
    <message>
        <source>Sampling and verdict</source>
        <translation>Sampling and verdict</translation>
    </message>
    <message>
        <source>Use these filters</source>
        <translation>Use these filters</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>Crop radius</source>
        <translation>Crop radius</translation>
    </message>
    <message>
        <source>Density cell</source>
        <translation>Density cell</translation>
    </message>
    <message>
        <source>Density min points</source>
        <translation>Density min points</translation>
    </message>
    <message>
        <source>Tau</source>
        <translation>Tau</translation>
    </message>
    <message>
        <source>Min opacity</source>
        <translation>Min opacity</translation>
    </message>
    <message>
        <source>Mesh surface samples</source>
        <translation>Mesh surface samples</translation>
    </message>
    <message>
        <source>Density</source>
        <translation>Density</translation>
    </message>
    <message>
        <source>Voxel</source>
        <translation>Voxel</translation>
    </message>
    <message>
        <source>Normal radius</source>
        <translation>Normal radius</translation>
    </message>
    <message>
        <source>Fpfh radius</source>
        <translation>Fpfh radius</translation>
    </message>
    <message>
        <source>Mutual</source>
        <translation>Mutual</translation>
    </message>
    <message>
        <source>Min mutual matches</source>
        <translation>Min mutual matches</translation>
    </message>
    <message>
        <source>One way when unreliable</source>
        <translation>One way when unreliable</translation>
    </message>
    <message>
        <source>Ratio</source>
        <translation>Ratio</translation>
    </message>
    <message>
        <source>Max keypoints</source>
        <translation>Max keypoints</translation>
    </message>
    <message>
        <source>Max correspondences</source>
        <translation>Max correspondences</translation>
    </message>
    <message>
        <source>Noise bound</source>
        <translation>Noise bound</translation>
    </message>
    <message>
        <source>Max clique time</source>
        <translation>Max clique time</translation>
    </message>
    <message>
        <source>Estimate scale</source>
        <translation>Estimate scale</translation>
    </message>
    <message>
        <source>Min inliers</source>
        <translation>Min inliers</translation>
    </message>
    <message>
        <source>Compatibility</source>
        <translation>Compatibility</translation>
    </message>
    <message>
        <source>Pivots</source>
        <translation>Pivots</translation>
    </message>
    <message>
        <source>Inlier threshold</source>
        <translation>Inlier threshold</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Iterations</translation>
    </message>
    <message>
        <source>Inlier distance</source>
        <translation>Inlier distance</translation>
    </message>
    <message>
        <source>Min sample distance</source>
        <translation>Min sample distance</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <source>Max correspondence</source>
        <translation>Max correspondence</translation>
    </message>
    <message>
        <source>Voxel resolution</source>
        <translation>Voxel resolution</translation>
    </message>
    <message>
        <source>Covariance neighbours</source>
        <translation>Covariance neighbours</translation>
    </message>
    <message>
        <source>Max iterations</source>
        <translation>Max iterations</translation>
    </message>
    <message>
        <source>Fine voxel</source>
        <translation>Fine voxel</translation>
    </message>
    <message>
        <source>Fitness distance</source>
        <translation>Fitness distance</translation>
    </message>
    <message>
        <source>Shift search</source>
        <translation>Shift search</translation>
    </message>
    <message>
        <source>Max profile shift</source>
        <translation>Max profile shift</translation>
    </message>
    <message>
        <source>Try turns</source>
        <translation>Try turns</translation>
    </message>
    <message>
        <source>Min fitness</source>
        <translation>Min fitness</translation>
    </message>
    <message>
        <source>Verdict: the search for a better place</source>
        <translation>Verdict: the search for a better place</translation>
    </message>
    <message>
        <source>Verdict: turned placements</source>
        <translation>Verdict: turned placements</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Up</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Units</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Axes</translation>
    </message>
    <message>
        <source>Unity axes</source>
        <translation>Unity axes</translation>
    </message>
</context>
<context>
    <name>mrc::studio::PlanEditor</name>
    <message>
        <source>A room's project</source>
        <translation>A room's project</translation>
    </message>
    <message>
        <source>MR-Compare projects (*.mrcproj)</source>
        <translation>MR-Compare projects (*.mrcproj)</translation>
    </message>
    <message>
        <source>Order file</source>
        <translation>Order file</translation>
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
        <translation>Conditions</translation>
    </message>
    <message>
        <source>Rooms</source>
        <translation>Rooms</translation>
    </message>
    <message>
        <source>Participants</source>
        <translation>Participants</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>Order</translation>
    </message>
    <message>
        <source>Questionnaires</source>
        <translation>Questionnaires</translation>
    </message>
    <message>
        <source>the methods compared, comma-separated: splatfacto, mcmc, postshot</source>
        <translation>the methods compared, comma-separated: splatfacto, mcmc, postshot</translation>
    </message>
    <message>
        <source>From the open project</source>
        <translation>From the open project</translation>
    </message>
    <message>
        <source>One condition per reconstruction of the open project, named after its file</source>
        <translation>One condition per reconstruction of the open project, named after its file</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Room</translation>
    </message>
    <message>
        <source>Project (its assets are the conditions' reconstructions)</source>
        <translation>Project (its assets are the conditions' reconstructions)</translation>
    </message>
    <message>
        <source>Add the open project</source>
        <translation>Add the open project</translation>
    </message>
    <message>
        <source>Add a project...</source>
        <translation>Add a project...</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Remove</translation>
    </message>
    <message>
        <source>Latin square (the paper's)</source>
        <translation>Latin square (the paper's)</translation>
    </message>
    <message>
        <source>Williams design (balanced for carry-over)</source>
        <translation>Williams design (balanced for carry-over)</translation>
    </message>
    <message>
        <source>From an order file</source>
        <translation>From an order file</translation>
    </message>
    <message>
        <source>CSV: participant,room,conditions (names, or letters such as ABECD)</source>
        <translation>CSV: participant,room,conditions (names, or letters such as ABECD)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Browse...</translation>
    </message>
    <message>
        <source>Visual consistency (8 items, 7 points, per reconstruction)</source>
        <translation>Visual consistency (8 items, 7 points, per reconstruction)</translation>
    </message>
    <message>
        <source>Perceived alignment (4 items, 5 points, per reconstruction)</source>
        <translation>Perceived alignment (4 items, 5 points, per reconstruction)</translation>
    </message>
    <message>
        <source>NASA-TLX after each room</source>
        <translation>NASA-TLX after each room</translation>
    </message>
    <message>
        <source>with the 15 pairwise weights</source>
        <translation>with the 15 pairwise weights</translation>
    </message>
    <message>
        <source>SSQ after each room (16 items, 0-3)</source>
        <translation>SSQ after each room (16 items, 0-3)</translation>
    </message>
    <message>
        <source>UMUX-LITE after each room</source>
        <translation>UMUX-LITE after each room</translation>
    </message>
    <message>
        <source>The participant also rates the reconstructions in the headset (else the experimenter enters them)</source>
        <translation>The participant also rates the reconstructions in the headset (else the experimenter enters them)</translation>
    </message>
    <message>
        <source>Preview orders</source>
        <translation>Preview orders</translation>
    </message>
    <message>
        <source>Save as new study...</source>
        <translation>Save as new study...</translation>
    </message>
    <message>
        <source>Apply to the open study</source>
        <translation>Apply to the open study</translation>
    </message>
    <message>
        <source>Participants already in the study keep their orders; new ones get the design's next orders</source>
        <translation>Participants already in the study keep their orders; new ones get the design's next orders</translation>
    </message>
    <message>
        <source>Choose the order file</source>
        <translation>Choose the order file</translation>
    </message>
    <message>
        <source>Room %1</source>
        <translation>Room %1</translation>
    </message>
</context>
<context>
    <name>mrc::studio::RegistrationPanel</name>
    <message>
        <source>Filtering</source>
        <translation>Filtering</translation>
    </message>
    <message>
        <source>Downsampling</source>
        <translation>Downsampling</translation>
    </message>
    <message>
        <source>Computing features</source>
        <translation>Computing features</translation>
    </message>
    <message>
        <source>Matching</source>
        <translation>Matching</translation>
    </message>
    <message>
        <source>Coarse alignment</source>
        <translation>Coarse alignment</translation>
    </message>
    <message>
        <source>Fine alignment</source>
        <translation>Fine alignment</translation>
    </message>
    <message>
        <source>Residual map</source>
        <translation>Residual map</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>Cancelled</translation>
    </message>
    <message>
        <source>Registration cancelled.</source>
        <translation>Registration cancelled.</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Failed: %1</translation>
    </message>
    <message>
        <source>Registration failed: %1</source>
        <translation>Registration failed: %1</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>The reconstruction to move: splats, a mesh or points</source>
        <translation>The reconstruction to move: splats, a mesh or points</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Target</translation>
    </message>
    <message>
        <source>The scan of the room it is registered to</source>
        <translation>The scan of the room it is registered to</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Preset</translation>
    </message>
    <message>
        <source>Coarse</source>
        <translation>Coarse</translation>
    </message>
    <message>
        <source>TLS-clique (TEASER++-style)</source>
        <translation>TLS-clique (TEASER++-style)</translation>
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
        <translation>None (start from the current pose)</translation>
    </message>
    <message>
        <source>Fine</source>
        <translation>Fine</translation>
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
        <translation>ICP (point to point)</translation>
    </message>
    <message>
        <source>ICP (point to plane)</source>
        <translation>ICP (point to plane)</translation>
    </message>
    <message>
        <source>None</source>
        <translation>None</translation>
    </message>
    <message>
        <source>Filter the source as the Filters panel shows</source>
        <translation>Filter the source as the Filters panel shows</translation>
    </message>
    <message>
        <source>On: crop, box, density, opacity and τ as set in the Filters panel. Off: the preset's source filters (the paper's: 10 m crop, 0.2 m / 3 density, τ at the median)</source>
        <translation>On: crop, box, density, opacity and τ as set in the Filters panel. Off: the preset's source filters (the paper's: 10 m crop, 0.2 m / 3 density, τ at the median)</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameters</translation>
    </message>
    <message>
        <source>Run registration</source>
        <translation>Run registration</translation>
    </message>
    <message>
        <source>Refine from here</source>
        <translation>Refine from here</translation>
    </message>
    <message>
        <source>Only the fine stage, starting from the source's current placement</source>
        <translation>Only the fine stage, starting from the source's current placement</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Method</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Time (s)</translation>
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
        <translation>Verdict</translation>
    </message>
    <message>
        <source>Display</source>
        <translation>Display</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>Before</source>
        <translation>Before</translation>
    </message>
    <message>
        <source>Final</source>
        <translation>Final</translation>
    </message>
    <message>
        <source>Animate coarse ↔ final</source>
        <translation>Animate coarse ↔ final</translation>
    </message>
    <message>
        <source>Contrasting colours (source orange, target blue)</source>
        <translation>Contrasting colours (source orange, target blue)</translation>
    </message>
    <message>
        <source>Residual map up to</source>
        <translation>Residual map up to</translation>
    </message>
    <message>
        <source>Correspondences</source>
        <translation>Correspondences</translation>
    </message>
    <message>
        <source>Share of the correspondences drawn</source>
        <translation>Share of the correspondences drawn</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>Anchored to</source>
        <translation>Anchored to</translation>
    </message>
    <message>
        <source>Scan frame</source>
        <translation>Scan frame</translation>
    </message>
    <message>
        <source>Spatial anchor</source>
        <translation>Spatial anchor</translation>
    </message>
    <message>
        <source>Anchor name</source>
        <translation>Anchor name</translation>
    </message>
    <message>
        <source>Anchor UUID</source>
        <translation>Anchor UUID</translation>
    </message>
    <message>
        <source>Export transform...</source>
        <translation>Export transform...</translation>
    </message>
    <message>
        <source>Report...</source>
        <translation>Report...</translation>
    </message>
    <message>
        <source>Align by point pairs...</source>
        <translation>Align by point pairs...</translation>
    </message>
    <message>
        <source>Open a reconstruction and a scan first.</source>
        <translation>Open a reconstruction and a scan first.</translation>
    </message>
    <message>
        <source>Source and target are the same asset.</source>
        <translation>Source and target are the same asset.</translation>
    </message>
    <message>
        <source>Registration parameters: %1</source>
        <translation>Registration parameters: %1</translation>
    </message>
    <message>
        <source>Starting...</source>
        <translation>Starting...</translation>
    </message>
    <message>
        <source>Registering %1 to %2 (%3)</source>
        <translation>Registering %1 to %2 (%3)</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>invalid</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>valid</translation>
    </message>
    <message>
        <source>valid, with warnings</source>
        <translation>valid, with warnings</translation>
    </message>
    <message>
        <source>No registration selected. Pick a source and a target and press Run.</source>
        <translation>No registration selected. Pick a source and a target and press Run.</translation>
    </message>
    <message>
        <source>✘ Registration failed</source>
        <translation>✘ Registration failed</translation>
    </message>
    <message>
        <source>⚠ Registered, with doubts</source>
        <translation>⚠ Registered, with doubts</translation>
    </message>
    <message>
        <source>✔ Registered</source>
        <translation>✔ Registered</translation>
    </message>
    <message>
        <source>3D Slider preview</source>
        <translation>3D Slider preview</translation>
    </message>
    <message>
        <source>The target seen through a hemisphere in the source, as in the headset; drag the sphere's handles to move and size it</source>
        <translation>The target seen through a hemisphere in the source, as in the headset; drag the sphere's handles to move and size it</translation>
    </message>
    <message>
        <source>Inverted</source>
        <translation>Inverted</translation>
    </message>
    <message>
        <source>to the nearest scan point</source>
        <translation>to the nearest scan point</translation>
    </message>
    <message>
        <source>to the scan's local plane</source>
        <translation>to the scan's local plane</translation>
    </message>
    <message>
        <source>Nearest point: cloud-to-cloud distance (includes the scan's point spacing). Local plane: distance to the plane through the 8 nearest scan points</source>
        <translation>Nearest point: cloud-to-cloud distance (includes the scan's point spacing). Local plane: distance to the plane through the 8 nearest scan points</translation>
    </message>
    <message>
        <source>Residuals: %1</source>
        <translation>Residuals: %1</translation>
    </message>
    <message>
        <source>max clique %L1 (exact)</source>
        <translation>max clique %L1 (exact)</translation>
    </message>
    <message>
        <source>max clique %L1 (the exact search hit its time budget: the best found)</source>
        <translation>max clique %L1 (the exact search hit its time budget: the best found)</translation>
    </message>
    <message>
        <source>Checking the result</source>
        <translation>Checking the result</translation>
    </message>
    <message>
        <source>doubtful</source>
        <translation>doubtful</translation>
    </message>
    <message>
        <source>⚠ Doubtful: the pose may be wrong</source>
        <translation>⚠ Doubtful: the pose may be wrong</translation>
    </message>
    <message>
        <source>The %L1 m radius crop left out %L2 of the source's %L3 points (%4 %)</source>
        <translation>The %L1 m radius crop left out %L2 of the source's %L3 points (%4 %)</translation>
    </message>
    <message>
        <source>As placed (moved since)</source>
        <translation>As placed (moved since)</translation>
    </message>
    <message>
        <source>Fitness: %L1 % of the fine stage's sample within %L2 cm of the scan, RMSE %L3 cm</source>
        <translation>Fitness: %L1 % of the fine stage's sample within %L2 cm of the scan, RMSE %L3 cm</translation>
    </message>
    <message>
        <source>No result: no point of the fine stage's sample lies within %L1 cm of the scan</source>
        <translation>No result: no point of the fine stage's sample lies within %L1 cm of the scan</translation>
    </message>
    <message>
        <source>Every source point: %L1 % within 1 cm, %L2 % within 2 cm, %L3 % within 5 cm (median %L4 cm)</source>
        <translation>Every source point: %L1 % within 1 cm, %L2 % within 2 cm, %L3 % within 5 cm (median %L4 cm)</translation>
    </message>
    <message>
        <source>The median distance is beyond the fitness distance: the scan may be sparser than the source (LiDAR lines), or the pose off where the sample did not look</source>
        <translation>The median distance is beyond the fitness distance: the scan may be sparser than the source (LiDAR lines), or the pose off where the sample did not look</translation>
    </message>
    <message>
        <source>Measuring the clouds' scale</source>
        <translation>Measuring the clouds' scale</translation>
    </message>
    <message>
        <source>auto: the paper's settings scaled to the data (a room keeps them); paper-realworld: the paper's settings for headset scans, never scaled; paper-replica: simulated scans; fast: coarser voxels; robust: larger noise bound and budgets</source>
        <translation>auto: the paper's settings scaled to the data (a room keeps them); paper-realworld: the paper's settings for headset scans, never scaled; paper-replica: simulated scans; fast: coarser voxels; robust: larger noise bound and budgets</translation>
    </message>
    <message>
        <source>Keep these lengths</source>
        <translation>Keep these lengths</translation>
    </message>
    <message>
        <source>Put the selected run's lengths into the parameters, where they stay as set: later runs no longer scale them</source>
        <translation>Put the selected run's lengths into the parameters, where they stay as set: later runs no longer scale them</translation>
    </message>
    <message>
        <source>Attempt %1 (%2): %3, fitness %L4 %%5</source>
        <translation>Attempt %1 (%2): %3, fitness %L4 %%5</translation>
    </message>
    <message>
        <source> — the result</source>
        <translation> — the result</translation>
    </message>
    <message>
        <source>Scale: %1
Lengths used: voxel %L2 m, normals %L3 m, FPFH %L4 m, noise bound %L5 m, fine voxel %L6 m, fitness within %L7 m</source>
        <translation>Scale: %1
Lengths used: voxel %L2 m, normals %L3 m, FPFH %L4 m, noise bound %L5 m, fine voxel %L6 m, fitness within %L7 m</translation>
    </message>
    <message>
        <source>as set</source>
        <translation>as set</translation>
    </message>
    <message>
        <source>The lengths of run %1 are kept: %2</source>
        <translation>The lengths of run %1 are kept: %2</translation>
    </message>
    <message>
        <source>Done in %L1 s</source>
        <translation>Done in %L1 s</translation>
    </message>
    <message>
        <source>%1 in %L2 s · %L3 → %L4 source points, %L5 → %L6 scan points · %L7 correspondences, %L8 coarse inliers
rotation (w x y z) %L9 %L10 %L11 %L12 · translation %L13 %L14 %L15 m</source>
        <translation>%1 in %L2 s · %L3 → %L4 source points, %L5 → %L6 scan points · %L7 correspondences, %L8 coarse inliers
rotation (w x y z) %L9 %L10 %L11 %L12 · translation %L13 %L14 %L15 m</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ResidualHistogram</name>
    <message>
        <source>No residuals</source>
        <translation>No residuals</translation>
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
    <message>
        <source>Remove from the scene</source>
        <translation>Remove from the scene</translation>
    </message>
</context>
<context>
    <name>mrc::studio::StudyWindow</name>
    <message>
        <source>Open study</source>
        <translation>Open study</translation>
    </message>
    <message>
        <source>MR-Compare studies (*.mrcstudy)</source>
        <translation>MR-Compare studies (*.mrcstudy)</translation>
    </message>
    <message>
        <source>Export the study as CSV into</source>
        <translation>Export the study as CSV into</translation>
    </message>
    <message>
        <source>New study</source>
        <translation>New study</translation>
    </message>
    <message>
        <source>Study %1 - MR-Compare Studio</source>
        <translation>Study %1 - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Study - MR-Compare Studio</source>
        <translation>Study - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Study file: %1</source>
        <translation>Study file: %1</translation>
    </message>
    <message>
        <source>No study open: plan one (and save it as a new study), or open one</source>
        <translation>No study open: plan one (and save it as a new study), or open one</translation>
    </message>
    <message>
        <source>Open study...</source>
        <translation>Open study...</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>Export CSV...</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Experimenter console</source>
        <translation>Experimenter console</translation>
    </message>
    <message>
        <source>The study was not opened: %1</source>
        <translation>The study was not opened: %1</translation>
    </message>
    <message>
        <source>Opened %1: %2 participants, %3 answers so far</source>
        <translation>Opened %1: %2 participants, %3 answers so far</translation>
    </message>
    <message>
        <source>The study was not made: %1</source>
        <translation>The study was not made: %1</translation>
    </message>
    <message>
        <source>The plan was not changed: %1</source>
        <translation>The plan was not changed: %1</translation>
    </message>
    <message>
        <source>The plan is changed: %1 participants</source>
        <translation>The plan is changed: %1 participants</translation>
    </message>
    <message>
        <source>Exported %1 CSV files to %2</source>
        <translation>Exported %1 CSV files to %2</translation>
    </message>
    <message>
        <source>Nothing was exported: %1</source>
        <translation>Nothing was exported: %1</translation>
    </message>
    <message>
        <source>Study report</source>
        <translation>Study report</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report...</source>
        <translation>Report...</translation>
    </message>
    <message>
        <source>No report was written: %1</source>
        <translation>No report was written: %1</translation>
    </message>
    <message>
        <source>Report written: %1 (%2 of %3 models fitted%4; the page and its figures: %5)</source>
        <translation>Report written: %1 (%2 of %3 models fitted%4; the page and its figures: %5)</translation>
    </message>
    <message>
        <source>, simulated data</source>
        <translation>, simulated data</translation>
    </message>
    <message>
        <source>Writing the study report...</source>
        <translation>Writing the study report...</translation>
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
        <translation>deg</translation>
    </message>
</context>
</TS>