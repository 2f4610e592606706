// The world frame every view, command and exported document works in: right-handed, metres, +y up,
// -z forward (OpenXR's stage and local spaces, glTF, OpenGL). A file's coordinates come into it
// through the asset's import transform: a unit scale and a turn that takes the file's up axis to +y.
// docs/conventions.md has the table of what each format's axes map to.
#pragma once

#include "mrc/model/scene.h"
#include "mrc/model/transform.h"

#include <string>

namespace mrc {

// The axis of a file's frame that points up (against gravity).
enum class UpAxis { PosX, NegX, PosY, NegY, PosZ, NegZ };
const char* toString(UpAxis up);  // "+x", "-x", "+y", "-y", "+z", "-z"
// "+z", "z", "-y", "Z" ...; throws ParameterError naming the accepted values.
UpAxis upAxisFromString(const std::string& name);
// The unit vector of the axis in the file's frame.
Eigen::Vector3d upVector(UpAxis up);

// The proper rotation (no mirror) that takes `up` to +y by the shortest turn: identity for +y,
// 180° about x for -y (an RDF camera frame), -90° about x for +z ((x, y, z) -> (x, z, -y), as
// Blender's glTF exporter does), and about z for ±x.
Eigen::Matrix3d rotationToWorld(UpAxis up);

// The import transform: scale by the unit's metres, then turn `up` to +y.
Transform importTransform(LengthUnit units, UpAxis up);

}  // namespace mrc
