#include "mrc/eval/marker_error.h"

#include "image_folder.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace mrc::eval {

namespace fs = std::filesystem;

CameraIntrinsics readOpenCvCamera(const std::string& path) {
    if (!fs::exists(path)) throw FileError(path, "no such file");
    CameraIntrinsics camera;
    try {
        cv::FileStorage file(path, cv::FileStorage::READ);
        if (!file.isOpened()) throw FileError(path, "not an OpenCV camera file");
        cv::Mat K, d;
        file["camera_matrix"] >> K;
        file["distortion_coefficients"] >> d;
        if (K.rows != 3 || K.cols != 3) throw FileError(path, "camera_matrix: expected a 3x3 matrix");
        K.convertTo(K, CV_64F);
        cv::cv2eigen(K, camera.matrix);
        if (!d.empty()) {
            d.convertTo(d, CV_64F);
            camera.distortion.assign(d.begin<double>(), d.end<double>());
        }
    } catch (const cv::Exception& e) {
        throw FileError(path, std::string("not an OpenCV camera file: ") + e.what());
    }
    if (!(camera.matrix(0, 0) > 0 && camera.matrix(1, 1) > 0))
        throw FileError(path, "camera_matrix: the focal lengths must be positive");
    return camera;
}

void writeOpenCvCamera(const std::string& path, const CameraIntrinsics& camera, int width, int height) {
    cv::FileStorage file(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    cv::Mat K;
    cv::eigen2cv(camera.matrix, K);
    file << "image_width" << width << "image_height" << height << "camera_matrix" << K;
    cv::Mat d(1, static_cast<int>(std::max<std::size_t>(5, camera.distortion.size())), CV_64F, cv::Scalar(0));
    for (std::size_t i = 0; i < camera.distortion.size(); ++i) d.at<double>(0, static_cast<int>(i)) = camera.distortion[i];
    file << "distortion_coefficients" << d;
    const std::string text = file.releaseAndGetString();
    writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

namespace {

struct Pose {
    Eigen::Matrix3d rotation;
    Eigen::Vector3d translation;  // the marker's centre in the camera's frame, metres
};

// IPPE for a square of side s with OpenCV's marker convention: corners from the top-left,
// clockwise, at (−s/2, s/2), (s/2, s/2), (s/2, −s/2), (−s/2, −s/2).
Pose poseOf(const DetectedMarker& m, double s, const CameraIntrinsics& camera, bool distorted) {
    const std::vector<cv::Point3d> object = {
        {-s / 2, s / 2, 0}, {s / 2, s / 2, 0}, {s / 2, -s / 2, 0}, {-s / 2, -s / 2, 0}};
    std::vector<cv::Point2d> image;
    for (const auto& c : m.corners) image.emplace_back(c.x(), c.y());
    cv::Mat K;
    cv::eigen2cv(camera.matrix, K);
    const cv::Mat d = distorted && !camera.distortion.empty() ? cv::Mat(camera.distortion, true) : cv::Mat();
    cv::Mat rvec, tvec;
    cv::solvePnP(object, image, K, d, rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE);
    cv::Mat R;
    cv::Rodrigues(rvec, R);
    Pose p;
    cv::cv2eigen(R, p.rotation);
    p.translation = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
    return p;
}

MarkerSummary summarise(int marker, const std::vector<const MarkerSample*>& samples) {
    MarkerSummary s;
    s.marker = marker;
    s.samples = static_cast<int>(samples.size());
    const auto stats = [&](double MarkerSample::*field, double& mean, double& sd) {
        mean = 0;
        for (const auto* x : samples) mean += x->*field;
        mean /= static_cast<double>(samples.size());
        double ss = 0;
        for (const auto* x : samples) ss += (x->*field - mean) * (x->*field - mean);
        sd = samples.size() > 1 ? std::sqrt(ss / static_cast<double>(samples.size() - 1)) : std::nan("");
    };
    stats(&MarkerSample::translation_cm, s.translation_mean_cm, s.translation_sd_cm);
    stats(&MarkerSample::rotation_deg, s.rotation_mean_deg, s.rotation_sd_deg);
    return s;
}

std::string number(double v, int digits) {
    if (!std::isfinite(v)) return "NA";
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

}  // namespace

MarkerErrorReport evaluateMarkerError(const std::string& images_folder, const std::string& renders_folder,
                                      const CameraIntrinsics& camera, const std::string& out_folder,
                                      const MarkerErrorParams& params) {
    if (!(params.marker_size_m > 0) || !std::isfinite(params.marker_size_m))
        throw ParameterError("the marker size must be a positive length in metres");
    MarkerErrorReport report;
    const auto images = detail::imagesByName(images_folder, report.problems),
               renders = detail::imagesByName(renders_folder, report.problems);
    for (const auto& [view, render] : renders)
        if (!images.count(view))
            report.problems.push_back(render + ": no image named " + view + " in " + images_folder);
    for (const auto& [view, image] : images) {
        auto render = renders.find(view);
        if (render == renders.end()) {
            report.problems.push_back(image + ": no render named " + view + " in " + renders_folder);
            continue;
        }
        MarkerDetections in_image, in_render;
        try {
            in_image = detectMarkers(image, params.detection);
            in_render = detectMarkers(render->second, params.detection);
        } catch (const FileError& e) {
            report.problems.push_back(std::string(e.what()) + " (view " + view + " left out)");
            continue;
        }
        std::map<int, const DetectedMarker*> rendered;
        for (const auto& m : in_render.markers) rendered[m.id] = &m;
        for (const auto& m : in_image.markers) {
            auto r = rendered.find(m.id);
            if (r == rendered.end()) {
                report.problems.push_back("view " + view + ": marker " + std::to_string(m.id) +
                                          " is in the image, not in the render");
                continue;
            }
            const Pose a = poseOf(m, params.marker_size_m, camera, true),
                       b = poseOf(*r->second, params.marker_size_m, camera, params.renders_distorted);
            const double angle =
                Eigen::AngleAxisd(a.rotation.transpose() * b.rotation).angle() * 180.0 / M_PI;
            report.samples.push_back({view, m.id, (b.translation - a.translation).norm() * 100.0, angle});
            rendered.erase(r);
        }
        for (const auto& [id, _] : rendered)
            report.problems.push_back("view " + view + ": marker " + std::to_string(id) +
                                      " is in the render, not in the image");
    }
    if (report.samples.empty()) {
        std::string message = "no marker was seen in both an image and its render:";
        for (const auto& p : report.problems) message += "\n  - " + p;
        throw ParameterError(message);
    }
    std::map<int, std::vector<const MarkerSample*>> by_marker;
    std::vector<const MarkerSample*> all;
    for (const auto& s : report.samples) {
        by_marker[s.marker].push_back(&s);
        all.push_back(&s);
    }
    for (const auto& [id, list] : by_marker) report.markers.push_back(summarise(id, list));
    report.room = summarise(-1, all);
    if (out_folder.empty()) return report;

    std::error_code error;
    fs::create_directories(out_folder, error);
    if (!fs::is_directory(out_folder)) throw FileError(out_folder, "cannot make the output folder");
    const auto write = [&](const std::string& name, const std::string& text) {
        const std::string path = (fs::path(out_folder) / name).string();
        writeFileAtomically(path, [&](std::ostream& o) { o << text; });
        report.written.push_back(path);
    };
    std::ostringstream samples, markers, md;
    samples << "view,marker,translation_cm,rotation_deg\n";
    for (const auto& s : report.samples)
        samples << s.view << "," << s.marker << "," << number(s.translation_cm, 4) << ","
                << number(s.rotation_deg, 4) << "\n";
    write("samples.csv", samples.str());
    markers << "marker,samples,translation_mean_cm,translation_sd_cm,rotation_mean_deg,rotation_sd_deg\n";
    md << "| marker | samples | ‖Δp‖ cm | |Δθ| ° |\n|---|---|---|---|\n";
    for (const MarkerSummary& m : report.markers) {
        markers << m.marker << "," << m.samples << "," << number(m.translation_mean_cm, 4) << ","
                << number(m.translation_sd_cm, 4) << "," << number(m.rotation_mean_deg, 4) << ","
                << number(m.rotation_sd_deg, 4) << "\n";
        md << "| " << m.marker << " | " << m.samples << " | " << number(m.translation_mean_cm, 2) << " ± "
           << number(m.translation_sd_cm, 2) << " | " << number(m.rotation_mean_deg, 2) << " ± "
           << number(m.rotation_sd_deg, 2) << " |\n";
    }
    md << "| all | " << report.room.samples << " | " << number(report.room.translation_mean_cm, 2) << " ± "
       << number(report.room.translation_sd_cm, 2) << " | " << number(report.room.rotation_mean_deg, 2)
       << " ± " << number(report.room.rotation_sd_deg, 2) << " |\n";
    write("markers.csv", markers.str());
    write("summary.md", md.str());
    nlohmann::json doc = {{"schema", "mrcompare.marker-error/1"},
                          {"marker_size_m", params.marker_size_m},
                          {"dictionary", params.detection.dictionary},
                          {"refinement", cornerRefinementName(params.detection.refinement)},
                          {"problems", report.problems}};
    const auto summaryJson = [](const MarkerSummary& m) {
        const auto nullable = [](double v) {
            return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
        };
        return nlohmann::json{{"samples", m.samples},
                              {"translation_mean_cm", m.translation_mean_cm},
                              {"translation_sd_cm", nullable(m.translation_sd_cm)},
                              {"rotation_mean_deg", m.rotation_mean_deg},
                              {"rotation_sd_deg", nullable(m.rotation_sd_deg)}};
    };
    doc["room"] = summaryJson(report.room);
    for (const auto& m : report.markers) {
        auto j = summaryJson(m);
        j["marker"] = m.marker;
        doc["markers"].push_back(j);
    }
    for (const auto& s : report.samples)
        doc["samples"].push_back({{"view", s.view},
                                  {"marker", s.marker},
                                  {"translation_cm", s.translation_cm},
                                  {"rotation_deg", s.rotation_deg}});
    write("summary.json", doc.dump(2));
    return report;
}

}  // namespace mrc::eval
