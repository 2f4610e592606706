// The ArUco-referenced registration error (the paper's ‖Δp‖ cm and |Δθ| °): markers on the room's
// walls are found in each real image (a see-through screenshot or photo) and in the render of the
// registered reconstruction from the same camera; each marker's pose is estimated in both (OpenCV's
// IPPE for squares, from its four corners and its printed size), and their difference, per marker
// and view, is the registration error there. Reported as mean ± SD per marker and over the room.
#pragma once

#include "mrc/eval/markers.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mrc::eval {

struct CameraIntrinsics {
    Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();  // fx, fy, cx, cy in pixels
    std::vector<double> distortion;                        // OpenCV's k1 k2 p1 p2 [k3 ...]; empty: none
};

// An OpenCV FileStorage camera (camera_matrix, distortion_coefficients), as OpenCV's calibration
// tools write it; throws FileError naming the file and the missing field.
CameraIntrinsics readOpenCvCamera(const std::string& path);
// Writes one in the same form (with image_width and image_height), atomically.
void writeOpenCvCamera(const std::string& path, const CameraIntrinsics& camera, int width, int height);

struct MarkerErrorParams {
    MarkerDetectionParams detection;
    double marker_size_m = 0.2;  // the printed black square's side
    // Renders are drawn with distortion-free intrinsics (the image's camera matrix, no distortion);
    // the images keep the camera's distortion.
    bool renders_distorted = false;
};

struct MarkerSample {
    std::string view;
    int marker = 0;
    double translation_cm = 0, rotation_deg = 0;  // render's marker pose against the image's
};

struct MarkerSummary {
    int marker = -1;  // -1: every marker of the room
    int samples = 0;
    double translation_mean_cm = 0, translation_sd_cm = 0, rotation_mean_deg = 0,
           rotation_sd_deg = 0;  // SD NaN for one sample
};

struct MarkerErrorReport {
    std::vector<MarkerSample> samples;
    std::vector<MarkerSummary> markers;  // per marker, by id
    MarkerSummary room;                  // over all samples
    std::vector<std::string>
        problems;  // markers seen in only one of a pair, unpaired files, unreadable images
    std::vector<std::string> written;
};

// Pairs images_folder's files with renders_folder's by name; writes samples.csv, markers.csv,
// summary.md and summary.json into out_folder (when not empty). Throws ParameterError when no
// marker is seen in both an image and its render.
MarkerErrorReport evaluateMarkerError(const std::string& images_folder, const std::string& renders_folder,
                                      const CameraIntrinsics& camera, const std::string& out_folder,
                                      const MarkerErrorParams& params = {});

}  // namespace mrc::eval
