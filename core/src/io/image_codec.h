// OpenCV-decoded pixels into mrc::Image (BGR(A) to RGB(A), 16-bit to 8-bit), for the readers.
#pragma once

#include "mrc/model/triangle_mesh.h"

#include <opencv2/core.hpp>

#include <string>

namespace mrc::io::detail {

Image toImage(const cv::Mat& decoded, const std::string& source);  // empty Image when `decoded` is empty

}  // namespace mrc::io::detail
