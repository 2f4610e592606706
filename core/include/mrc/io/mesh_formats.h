// Meshes through assimp: OBJ+MTL, glTF/GLB, FBX, PLY, DAE, STL, with their textures (decoded with
// OpenCV) and what the file says about units and the up axis.
#pragma once

#include "mrc/io/read_report.h"
#include "mrc/model/scene.h"
#include "mrc/model/triangle_mesh.h"

#include <optional>
#include <string>

namespace mrc::io {

struct MeshFileFacts {
    std::optional<LengthUnit> stated_units;  // from the file (glTF: metres; FBX/DAE metadata), if any
    std::string up_axis;                     // "+y", "-z", ... as the format or file states; "" unknown
    bool up_axis_by_format = false;          // the format's convention (glTF), not the file's statement
    std::string source_format;               // assimp's name for the format
};

// Wavefront OBJ (+ MTL) with our own streaming reader: memory stays under twice the mesh.
TriangleMesh readObj(const std::string& path, ReadReport& report);

// Any supported mesh file: OBJ through readObj, the rest through assimp.
TriangleMesh readMesh(const std::string& path, ReadReport& report, MeshFileFacts* facts = nullptr);
bool meshExtensionSupported(const std::string& extension);

}  // namespace mrc::io
