#include "mrc/eval/markers.h"

#include "mrc/util/error.h"

#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <map>

namespace mrc::eval {

CornerRefinement cornerRefinementFromName(const std::string& name) {
    if (name == "none") return CornerRefinement::None;
    if (name == "subpix") return CornerRefinement::Subpix;
    if (name == "contour") return CornerRefinement::Contour;
    if (name == "apriltag") return CornerRefinement::AprilTag;
    throw ParameterError("unknown corner refinement '" + name + "' (none, subpix, contour, apriltag)");
}

std::string cornerRefinementName(CornerRefinement r) {
    switch (r) {
        case CornerRefinement::None:
            return "none";
        case CornerRefinement::Subpix:
            return "subpix";
        case CornerRefinement::Contour:
            return "contour";
        case CornerRefinement::AprilTag:
            return "apriltag";
    }
    return "?";
}

namespace {

cv::Ptr<cv::aruco::Dictionary> dictionaryOf(const std::string& name) {
    static const std::map<std::string, cv::aruco::PREDEFINED_DICTIONARY_NAME> predefined = {
        {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
        {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
        {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
        {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
        {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
        {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
        {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
        {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
        {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
        {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
        {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
        {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
        {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
        {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
        {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
        {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
        {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
        {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
        {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
        {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
        {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11}};
    if (auto it = predefined.find(name); it != predefined.end())
        return cv::aruco::getPredefinedDictionary(it->second);
    if (!std::filesystem::exists(name)) {
        std::string known;
        for (const auto& [n, _] : predefined) known += (known.empty() ? "" : ", ") + n;
        throw ParameterError("unknown dictionary '" + name + "': name a predefined one (" + known +
                             ") or a dictionary file");
    }
    try {
        cv::FileStorage file(name, cv::FileStorage::READ);
        if (!file.isOpened()) throw FileError(name, "cannot open the dictionary file");
        const int markers = static_cast<int>(file["nmarkers"]), size = static_cast<int>(file["markersize"]);
        if (markers <= 0 || size <= 0)
            throw FileError(name, "not a marker dictionary (needs nmarkers, markersize and marker_<i>)");
        cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::Dictionary::create(markers, size);
        if (!dictionary->readDictionary(file.root()))
            throw FileError(name, "not a marker dictionary (needs nmarkers, markersize and marker_<i>)");
        return dictionary;
    } catch (const cv::Exception& e) {
        throw FileError(name, std::string("not a marker dictionary: ") + e.what());
    }
}

}  // namespace

MarkerDetections detectMarkers(const std::string& image_path, const MarkerDetectionParams& params) {
    const cv::Ptr<cv::aruco::Dictionary> dictionary = dictionaryOf(params.dictionary);
    if (!std::filesystem::exists(image_path)) throw FileError(image_path, "no such file");
    const cv::Mat image = cv::imread(image_path, cv::IMREAD_COLOR);
    if (image.empty()) throw FileError(image_path, "not an image OpenCV can read");
    cv::Ptr<cv::aruco::DetectorParameters> detector =
        cv::aruco::DetectorParameters::create();  // OpenCV's defaults
    detector->cornerRefinementMethod =
        params.refinement == CornerRefinement::None      ? cv::aruco::CORNER_REFINE_NONE
        : params.refinement == CornerRefinement::Subpix  ? cv::aruco::CORNER_REFINE_SUBPIX
        : params.refinement == CornerRefinement::Contour ? cv::aruco::CORNER_REFINE_CONTOUR
                                                         : cv::aruco::CORNER_REFINE_APRILTAG;
    std::vector<std::vector<cv::Point2f>> corners, rejected;
    std::vector<int> ids;
    cv::aruco::detectMarkers(image, dictionary, corners, ids, detector, rejected);
    MarkerDetections out;
    out.image = image_path;
    out.width = image.cols;
    out.height = image.rows;
    out.rejected = static_cast<int>(rejected.size());
    for (std::size_t k = 0; k < ids.size(); ++k) {
        DetectedMarker m;
        m.id = ids[k];
        for (int c = 0; c < 4; ++c)
            m.corners[static_cast<std::size_t>(c)] = Eigen::Vector2d(
                corners[k][static_cast<std::size_t>(c)].x, corners[k][static_cast<std::size_t>(c)].y);
        out.markers.push_back(m);
    }
    std::sort(out.markers.begin(), out.markers.end(),
              [](const DetectedMarker& a, const DetectedMarker& b) { return a.id < b.id; });
    return out;
}

}  // namespace mrc::eval
