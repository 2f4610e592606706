// ArUco markers in photos and see-through screenshots (OpenCV 4.6's contrib aruco module, the
// pre-4.7 API): which markers an image shows and where their corners are, for checking a setup
// before the ArUco-referenced registration error (mrcompare eval markers).
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace mrc::eval {

enum class CornerRefinement { None, Subpix, Contour, AprilTag };
CornerRefinement cornerRefinementFromName(
    const std::string& name);  // none | subpix | contour | apriltag; throws ParameterError
std::string cornerRefinementName(CornerRefinement refinement);

struct MarkerDetectionParams {
    // A predefined dictionary (DICT_4X4_50 ... DICT_7X7_1000, DICT_ARUCO_ORIGINAL,
    // DICT_APRILTAG_16h5 ... 36h11) or an OpenCV FileStorage file of a custom one (nmarkers,
    // markersize, marker_<i> bit strings, as aruco's tutorial_dict.yml).
    std::string dictionary = "DICT_4X4_50";
    // SUBPIX by default: OpenCV's own default (none) leaves corners on whole pixels, which at 1 m
    // from a 20 cm marker costs millimetres in its pose.
    CornerRefinement refinement = CornerRefinement::Subpix;
};

struct DetectedMarker {
    int id = 0;
    // Clockwise from the marker's own top-left corner, (x, y) in pixels, the origin at the centre
    // of the top-left pixel (OpenCV's convention).
    std::array<Eigen::Vector2d, 4> corners;
};

struct MarkerDetections {
    std::string image;
    int width = 0, height = 0;
    std::vector<DetectedMarker> markers;  // by id
    int rejected = 0;                     // candidate squares that decoded to no marker
};

// Throws FileError for an unreadable image or dictionary file, ParameterError for an unknown
// dictionary name.
MarkerDetections detectMarkers(const std::string& image_path, const MarkerDetectionParams& params = {});

}  // namespace mrc::eval
