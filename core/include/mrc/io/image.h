// Reading 8-bit images (PNG, JPEG, ...) through OpenCV: textures of meshes, the 3D Slider's mask.
#pragma once

#include "mrc/model/triangle_mesh.h"

#include <string>

namespace mrc::io {

Image readImage(const std::string& path);  // RGB(A) or grey, rows top to bottom; throws FileError

}  // namespace mrc::io
