// Deterministic procedural indoor scenes for the controlled benchmark: rooms from 3 x 3 m to
// 7 x 5 m with walls, floor, ceiling, doors, tables, shelves, chairs, thin objects and clutter, as
// triangle meshes in metres, y up, floor at y = 0.
#pragma once

#include "mrc/model/triangle_mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrc::sim {

// The eight named scenes, smallest to largest.
std::vector<std::string> sceneNames();

// A scene by name (one of sceneNames()) and seed; the seed varies the furniture, not the room.
// Throws ParameterError for an unknown name.
TriangleMesh proceduralScene(const std::string& name, std::uint64_t seed = 1);

}  // namespace mrc::sim
