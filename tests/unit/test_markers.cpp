// ArUco markers (core/include/mrc/eval/markers.h) on the real photos of OpenCV's tutorials
// (../shared/data/images/aruco): exactly the ids OpenCV's own test expects, unrefined corners
// within its 1 px of the test's gold, SUBPIX corners within 0.5 px of OpenCV 4.6's.
#include "test_helpers.h"

#include "mrc/cli/cli.h"
#include "mrc/eval/markers.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace mrc::eval {
namespace {

using nlohmann::json;

json references() {
    std::ifstream in(test::sharedData("images/aruco/detections_opencv46.json"));
    return json::parse(in);
}

std::string dictionaryFor(const json& image) {
    const std::string d = image["dictionary"];
    return d.find(".yml") != std::string::npos ? test::sharedData("images/aruco/" + d) : d;
}

double worstCornerDistance(const MarkerDetections& found, const json& reference) {
    double worst = 0;
    for (const auto& m : found.markers) {
        const json& corners = reference.at(std::to_string(m.id));
        for (int c = 0; c < 4; ++c)
            worst = std::max(
                worst,
                std::max(
                    std::fabs(m.corners[static_cast<std::size_t>(c)].x() - corners[c][0].get<double>()),
                    std::fabs(m.corners[static_cast<std::size_t>(c)].y() - corners[c][1].get<double>())));
    }
    return worst;
}

TEST(Markers, TheTutorialPhotosGiveOpenCvsIdsAndCorners) {
    MRC_REQUIRE_SHARED_DATA("images/aruco/detections_opencv46.json");
    const json ref = references();
    for (const auto& [name, image] : ref["images"].items()) {
        std::vector<int> expected = image["ids"].get<std::vector<int>>();
        for (const CornerRefinement refinement : {CornerRefinement::None, CornerRefinement::Subpix}) {
            MarkerDetectionParams params;
            params.dictionary = dictionaryFor(image);
            params.refinement = refinement;
            const MarkerDetections found = detectMarkers(test::sharedData("images/aruco/" + name), params);
            std::vector<int> ids;
            for (const auto& m : found.markers) ids.push_back(m.id);
            EXPECT_EQ(ids, expected) << name << " " << cornerRefinementName(refinement);
            EXPECT_EQ(found.width, image["width"].get<int>());
            if (refinement == CornerRefinement::None) {
                EXPECT_LE(worstCornerDistance(found, image["gold_corners_from_test"]), 1.0 + 1e-9) << name;
                EXPECT_LE(worstCornerDistance(found, image["opencv46_corners_unrefined"]), 1e-3) << name;
            } else {
                const double d = worstCornerDistance(found, image["opencv46_corners_subpix"]);
                EXPECT_LE(d, 0.5) << name;
                std::printf("%s: %zu markers, SUBPIX corners within %.4f px of OpenCV 4.6's\n", name.c_str(),
                            found.markers.size(), d);
            }
        }
    }
}

TEST(Markers, BadInputIsNamed) {
    MRC_REQUIRE_SHARED_DATA("images/aruco/singlemarkersoriginal.jpg");
    const std::string photo = test::sharedData("images/aruco/singlemarkersoriginal.jpg");
    MarkerDetectionParams params;
    params.dictionary = "DICT_9X9_1";
    try {
        detectMarkers(photo, params);
        ADD_FAILURE() << "an unknown dictionary was used";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown dictionary 'DICT_9X9_1'"), std::string::npos)
            << e.what();
    }
    const std::string dir = test::tempDir("markers_bad");
    test::writeText(dir + "/not.yml", "%YAML:1.0\nsomething: 1\n");
    params.dictionary = dir + "/not.yml";
    EXPECT_THROW(detectMarkers(photo, params), FileError);
    params.dictionary = "DICT_6X6_250";
    test::writeText(dir + "/broken.jpg", "not a JPEG");
    EXPECT_THROW(detectMarkers(dir + "/broken.jpg", params), FileError);
    // The wrong dictionary: nothing found, and the command says how many candidates it rejected.
    params.dictionary = "DICT_4X4_50";
    const MarkerDetections none = detectMarkers(test::sharedData("images/aruco/choriginal.jpg"), params);
    EXPECT_TRUE(none.markers.empty());
    EXPECT_GT(none.rejected, 0);
    EXPECT_THROW(cornerRefinementFromName("fancy"), ParameterError);
}

TEST(Markers, TheCommandListsWhatItFinds) {
    MRC_REQUIRE_SHARED_DATA("images/aruco/singlemarkersoriginal.jpg");
    const std::string photo = test::sharedData("images/aruco/singlemarkersoriginal.jpg"),
                      missing = test::tempDir("markers_cli") + "/none.jpg";
    std::ostringstream out, err;
    const char* argv[] = {"mrcompare",   "--json",        "eval",         "markers",
                          photo.c_str(), missing.c_str(), "--dictionary", "DICT_6X6_250"};
    EXPECT_EQ(cli::run(8, argv, out, err), 1);  // one image could not be read
    EXPECT_NE(err.str().find("none.jpg: no such file"), std::string::npos) << err.str();
    const json doc = json::parse(out.str());
    ASSERT_EQ(doc["images"].size(), 2u);
    EXPECT_EQ(doc["images"][0]["markers"].size(), 6u);
    EXPECT_EQ(doc["images"][0]["markers"][0]["id"], 23);
    EXPECT_TRUE(doc["images"][1].contains("error"));
}

}  // namespace
}  // namespace mrc::eval
