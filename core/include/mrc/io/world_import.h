// Bringing a file into the world frame (mrc/model/world_frame.h): the one way every view and
// command reads an asset it shows, registers, scans or exports, so that the studio, `render`,
// `register`, `scan-sim` and the reports agree on where a model is and which way is up. `load`
// (mrc/io/load.h) keeps the file's own coordinates for `convert` and the format tests.
#pragma once

#include "mrc/io/load.h"
#include "mrc/model/world_frame.h"

#include <string>
#include <vector>

namespace mrc::io {

// How a file came into the world frame, kept with an asset after its data was read.
struct ImportFrame {
    LengthUnit units = LengthUnit::Metres;
    std::string up = "+y";  // the file's axis taken as up
    Message up_reason;
    Transform transform;    // file coordinates to world: scale by the units, turn up to +y
};
ImportFrame importFrameOf(const LoadResult& loaded);

// Which axis of a loaded file points up, and why (a sentence in context "UpAxis" for logs and documents).
struct UpDecision {
    UpAxis up = UpAxis::PosY;
    Message reason;
    bool guessed = false;  // from the model's shape, not a statement
};

// `choice` "auto" or an axis. Auto takes, in order: the file's own statement (a PLY header's
// "Vertical axis", FBX's UpAxis); for 3DGS, the frame its format implies (COLMAP-trained PLY and
// RDF files: -y; SPZ's RUB: +y); for room-sized meshes and point clouds (3 m or more across)
// whose height is plainly their smallest side, that side (a room lies flat: habitat's glTF
// rooms and LiDAR scans are z-up whatever their format says); for a point cloud smaller than a
// room whose normals face a viewer looking along +z, a depth camera's frame (-y); then the
// format's convention (glTF's +y); else +y. `units` scales the positions for the room-size test.
UpDecision decideUpAxis(const LoadResult& loaded, const std::string& choice);

// The axis a shape's extent suggests as up: room-sized (largest robust extent ≥ 3 m) with the
// smallest robust extent (2nd-98th percentile) under half of the next. `metres_per_unit` scales.
// False when the shape does not tell.
bool upAxisFromShape(const FloatArray& xyz, double metres_per_unit, UpAxis& up, Message& reason);

// The axis a point cloud's normals suggest as up: when most of them (60 %) face a viewer looking
// along +z and almost none (1 %) face the other way, the cloud is in a depth camera's frame as
// OpenCV, Open3D, Kinect and RealSense write it (x right, y down, z forward: an RGB-D fragment
// such as Redwood's), so up is -y. Needs normals oriented toward the sensor, as PCL and Open3D
// orient them; false otherwise (normals facing +z fit a z-up ground scan as well as an OpenGL
// camera, so they decide nothing).
bool upAxisFromViewDirection(const FloatArray& normals, UpAxis& up, Message& reason);

// load() and then into the world frame: the data scaled to metres and turned so that up is +y;
// `import_transform`, `world_up` and `world_up_reason` say what was done. Throws as load() does,
// and ParameterError for an `up` that is no axis.
LoadResult loadIntoWorld(const std::string& path, const LoadOptions& options = {},
                         const plugin::Registry& registry = plugin::Registry::global());

// The read option "up" every format takes (a Choice of "auto" and the six axes).
plugin::ParameterSpec upAxisParameterSpec();

// Splits command-line read options ("name=value") into the generic `up` and the importer's own,
// parsed against the importer that reads `path` (or `options.format`). Throws ParameterError
// naming the option and listing the names the importer takes.
LoadOptions loadOptionsFromText(const std::string& path, const std::vector<std::string>& pairs, const std::string& format = {},
                                const plugin::Registry& registry = plugin::Registry::global());

}  // namespace mrc::io
