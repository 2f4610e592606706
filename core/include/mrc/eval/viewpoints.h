// Evaluation viewpoints: the cameras of the real images (see-through screenshots, photos) that
// renders of a registered reconstruction are compared with. Read from a COLMAP text model
// (cameras.txt, images.txt) or a TUM trajectory with intrinsics, in the room's world frame as mrcompare reads
// the scan (metres, +y up); rendered with distortion-free pinhole intrinsics at each image's size (mrcompare
// eval render). Built into mrc_render, as the views it makes are the renderer's.
#pragma once

#include "mrc/render/camera.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace mrc::eval {

struct Viewpoint {
    std::string name;           // the image's file name without folder and extension
    int width = 0, height = 0;  // pixels
    double fx = 0, fy = 0, cx = 0,
           cy = 0;  // OpenCV's pinhole: pixels, the origin at the top-left pixel's centre
    Eigen::Isometry3d world_to_camera =
        Eigen::Isometry3d::Identity();  // OpenCV's camera: x right, y down, z forward
    bool had_distortion = false;        // the camera model has distortion terms, left out of the renders
};

// COLMAP's text model: cameras.txt (SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV,
// FULL_OPENCV; distortion terms are noted, not rendered) and images.txt (IMAGE_ID QW QX QY QZ TX TY
// TZ CAMERA_ID NAME, world to camera, then a line of 2-D points). Throws FileError naming the file
// and line.
std::vector<Viewpoint> readColmapViewpoints(const std::string& cameras_txt, const std::string& images_txt);

// A TUM-style trajectory (timestamp tx ty tz qx qy qz qw, camera to world, the camera's optical
// frame as OpenCV's) with one pinhole camera for all: a viewpoint per line, named by its timestamp
// with six decimals as TUM names its images (1305031102.175304). Throws FileError naming the line.
std::vector<Viewpoint> readTumViewpoints(const std::string& trajectory, int width, int height, double fx,
                                         double fy, double cx, double cy);

// The renderer's view of a viewpoint: its projection keeps the pixel grid exactly (a point OpenCV
// projects to (u, v) lands on that pixel of the render).
render::View viewOf(const Viewpoint& viewpoint, double near_m = 0.05, double far_m = 200.0);

}  // namespace mrc::eval
