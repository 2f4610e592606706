// mrcompare eval visual (core/include/mrc/eval/visual_consistency.h): renders against images of
// the same views, on the shared reference photo: an exact render scores perfectly, a blurred and
// a shifted one worse on every metric, the shift search finds the shift, coverage from alpha,
// problems one line each, and the means reach a study's objective measures.
#include "test_helpers.h"

#include "mrc/cli/cli.h"
#include "mrc/eval/visual_consistency.h"
#include "mrc/io/image.h"
#include "mrc/study/analysis.h"
#include "mrc/study/simulated_study.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mrc::eval {
namespace {

namespace fs = std::filesystem;

// An RGB(A) image written as PNG (OpenCV writes BGR).
void writePng(const std::string& path, const Image& image) {
    cv::Mat m(image.height, image.width, image.channels == 4 ? CV_8UC4 : CV_8UC3,
              const_cast<std::uint8_t*>(image.pixels.data()));
    cv::Mat bgr;
    cv::cvtColor(m, bgr, image.channels == 4 ? cv::COLOR_RGBA2BGRA : cv::COLOR_RGB2BGR);
    ASSERT_TRUE(cv::imwrite(path, bgr)) << path;
}

Image shifted(const Image& in, int dx) {  // content moved right by dx, the left edge repeated
    Image out = in;
    for (int r = 0; r < in.height; ++r)
        for (int c = 0; c < in.width; ++c)
            for (int k = 0; k < 3; ++k)
                out.pixels[(static_cast<std::size_t>(r) * in.width + c) * 3 + k] =
                    in.pixels[(static_cast<std::size_t>(r) * in.width + std::max(0, c - dx)) * 3 + k];
    return out;
}

const MetricSummary& summaryOf(const VisualReport& r, const std::string& reconstruction,
                               const std::string& metric) {
    for (const auto& s : r.summary)
        if (s.reconstruction == reconstruction && s.metric == metric) return s;
    throw std::runtime_error("no " + metric + " for " + reconstruction);
}

TEST(VisualConsistency, RanksExactBlurredAndShiftedRendersAndFindsTheShift) {
    MRC_REQUIRE_SHARED_DATA("images/metrics/astronaut.png");
    const std::string dir = test::tempDir("visual_consistency");
    for (const char* f : {"images", "exact", "blurred", "shifted"}) fs::create_directories(dir + "/" + f);
    const Image photo = io::readImage(test::sharedData("images/metrics/astronaut.png"));
    const Image blur = io::readImage(test::sharedData("images/metrics/astronaut_blur.png"));
    // Two views: the photo and its mirror image.
    Image mirrored = photo;
    for (int r = 0; r < photo.height; ++r)
        for (int c = 0; c < photo.width; ++c)
            for (int k = 0; k < 3; ++k)
                mirrored.pixels[(static_cast<std::size_t>(r) * photo.width + c) * 3 + k] =
                    photo.pixels[(static_cast<std::size_t>(r) * photo.width + photo.width - 1 - c) * 3 + k];
    writePng(dir + "/images/view1.png", photo);
    writePng(dir + "/images/view2.png", mirrored);
    writePng(dir + "/exact/view1.png", photo);
    writePng(dir + "/exact/view2.png", mirrored);
    writePng(dir + "/blurred/view1.png", blur);
    writePng(dir + "/shifted/view1.png", shifted(photo, 3));
    writePng(dir + "/shifted/view2.png", shifted(mirrored, 3));
    // A render that covers only the upper half (alpha 0 below): compared there only.
    Image half{photo.width, photo.height, 4,
               std::vector<std::uint8_t>(static_cast<std::size_t>(photo.width) * photo.height * 4), ""};
    for (std::size_t p = 0; p < static_cast<std::size_t>(photo.width) * photo.height; ++p) {
        for (int k = 0; k < 3; ++k) half.pixels[p * 4 + k] = mirrored.pixels[p * 3 + k];
        half.pixels[p * 4 + 3] = p < static_cast<std::size_t>(photo.width) * photo.height / 2 ? 255 : 0;
        if (half.pixels[p * 4 + 3] == 0) half.pixels[p * 4] = 0;  // garbage where nothing was rendered
    }
    writePng(dir + "/blurred/view2.png", half);
    VisualParams params;
    params.shift_px = 4;
    const VisualReport report = evaluateVisualConsistency(
        {{"exact", dir + "/exact"}, {"blurred", dir + "/blurred"}, {"shifted", dir + "/shifted"}},
        dir + "/images", "", dir + "/out", params);
    EXPECT_TRUE(report.problems.empty()) << report.problems.front();
    ASSERT_EQ(report.views.size(), 6u);
    EXPECT_TRUE(std::isinf(summaryOf(report, "exact", "psnr_db").mean));
    EXPECT_DOUBLE_EQ(summaryOf(report, "exact", "ssim").mean, 1.0);
    EXPECT_DOUBLE_EQ(summaryOf(report, "exact", "flip").mean, 0.0);
    for (const char* worse : {"blurred", "shifted"}) {
        EXPECT_LT(summaryOf(report, worse, "ssim").mean, 0.99) << worse;
        EXPECT_GT(summaryOf(report, worse, "flip").mean, 0.01) << worse;
    }
    EXPECT_TRUE(std::isfinite(summaryOf(report, "shifted", "psnr_db").mean));
    EXPECT_TRUE(std::isinf(
        summaryOf(report, "blurred", "psnr_db").mean));  // its second view is exact where it covers
    for (const ViewScores& v : report.views) {
        if (v.reconstruction == "shifted") {
            EXPECT_EQ(v.shift_x_px, -3) << v.view;  // the render's pixel x shows the image's x - 3
            EXPECT_EQ(v.shift_y_px, 0) << v.view;
            EXPECT_GT(v.shifted_psnr_db, v.psnr_db + 10) << v.view;
            EXPECT_LT(v.shifted_flip, v.flip) << v.view;
        }
        if (v.reconstruction == "blurred" && v.view == "view2") {
            EXPECT_EQ(v.pixels, photo.width * photo.height / 2);  // the alpha's coverage
            EXPECT_TRUE(std::isinf(v.psnr_db));                   // the covered half is exact
            EXPECT_TRUE(std::isnan(v.ms_ssim));                   // no masked MS-SSIM
        }
        EXPECT_TRUE(fs::exists(v.flip_map)) << v.flip_map;
    }
    for (const char* f : {"per_view.csv", "summary.csv", "summary.md", "summary.json", "views.png"})
        EXPECT_TRUE(fs::exists(dir + "/out/" + f)) << f;
    std::ifstream md(dir + "/out/summary.md");
    const std::string table((std::istreambuf_iterator<char>(md)), {});
    EXPECT_NE(table.find("| exact | 2 |"), std::string::npos) << table;
    EXPECT_NE(table.find("flip ↓"), std::string::npos) << table;
}

TEST(VisualConsistency, BadPairsAreNamedAndTheRestEvaluated) {
    MRC_REQUIRE_SHARED_DATA("images/metrics/camera.png");
    const std::string dir = test::tempDir("visual_consistency_bad");
    for (const char* f : {"images", "renders"}) fs::create_directories(dir + "/" + f);
    fs::copy_file(test::sharedData("images/metrics/camera.png"), dir + "/images/a.png");
    fs::copy_file(test::sharedData("images/metrics/camera_A.png"), dir + "/renders/a.png");
    fs::copy_file(test::sharedData("images/metrics/camera.png"), dir + "/images/only_image.png");
    fs::copy_file(test::sharedData("images/metrics/camera.png"), dir + "/renders/only_render.png");
    test::writeText(dir + "/images/broken.png", "not a PNG");
    test::writeText(dir + "/renders/broken.png", "not a PNG either");
    const Image camera = io::readImage(test::sharedData("images/metrics/camera.png"));
    cv::Mat small(100, 80, CV_8UC3, cv::Scalar(1, 2, 3));
    cv::imwrite(dir + "/images/small.png", small);
    fs::copy_file(test::sharedData("images/metrics/camera.png"), dir + "/renders/small.png");
    const VisualReport report =
        evaluateVisualConsistency({{"r", dir + "/renders"}}, dir + "/images", "", dir + "/out");
    ASSERT_EQ(report.views.size(), 1u);
    EXPECT_NEAR(report.views[0].flip, 0.176887900, 1e-4);  // FLIP's own value for this pair
    std::string all;
    for (const auto& p : report.problems) all += p + "\n";
    EXPECT_NE(all.find("only_render.png: no image named only_render"), std::string::npos) << all;
    EXPECT_NE(all.find("only_image.png: no render of r named only_image"), std::string::npos) << all;
    EXPECT_NE(all.find("broken.png"), std::string::npos) << all;
    EXPECT_NE(all.find("small.png is 512x512, " + dir +
                       "/images/small.png 80x100: render each view at its image's size"),
              std::string::npos)
        << all;
    EXPECT_EQ(report.problems.size(), 4u) << all;
    // Nothing comparable at all: an error listing why.
    fs::remove(dir + "/renders/a.png");
    try {
        evaluateVisualConsistency({{"r", dir + "/renders"}}, dir + "/images", "", dir + "/out2");
        ADD_FAILURE() << "no pair, yet no error";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("no view could be compared"), std::string::npos) << e.what();
    }
    EXPECT_THROW(evaluateVisualConsistency({{"r", dir + "/nowhere"}}, dir + "/images", "", dir + "/out3"),
                 FileError);
}

// From the command line into a study: the means become the room's objective measures, and the
// analysis correlates the ratings with them.
TEST(VisualConsistency, TheCommandPutsTheMeansIntoAStudy) {
    MRC_REQUIRE_SHARED_DATA("images/metrics/camera.png");
    const std::string dir = test::tempDir("visual_consistency_cli");
    study::SimulatedStudyRequest request;
    request.participants = 6;
    request.rooms = {"office"};
    const std::string study_file = dir + "/s.mrcstudy";
    study::writeSimulatedStudy(study_file, request);
    fs::create_directories(dir + "/images");
    fs::copy_file(test::sharedData("images/metrics/camera.png"), dir + "/images/v.png");
    const char* distortions[] = {"camera.png", "camera_A.png", "camera_B.png", "camera_A.png",
                                 "camera_B.png"};
    std::vector<std::string> args = {"mrcompare",     "eval",   "visual",     "--images",
                                     dir + "/images", "--out",  dir + "/out", "--study",
                                     study_file,      "--room", "office"};
    for (std::size_t c = 0; c < request.conditions.size(); ++c) {
        fs::create_directories(dir + "/" + request.conditions[c]);
        fs::copy_file(test::sharedData(std::string("images/metrics/") + distortions[c]),
                      dir + "/" + request.conditions[c] + "/v.png");
        args.push_back("--renders");
        args.push_back(request.conditions[c] + "=" + dir + "/" + request.conditions[c]);
    }
    std::vector<const char*> argv;
    for (const auto& s : args) argv.push_back(s.c_str());
    std::ostringstream out, err;
    ASSERT_EQ(cli::run(static_cast<int>(argv.size()), argv.data(), out, err), 0) << err.str();
    EXPECT_NE(out.str().find("5 views compared"), std::string::npos) << out.str();
    study::StudyDatabase db(study_file);
    const study::StudyAnalysis a = study::analyseStudy(db);
    int flip = 0;
    for (const auto& m : a.objective)
        if (m.metric == "flip" && m.room == "office") {
            ++flip;
            EXPECT_FALSE(m.higher_is_better);
            if (m.condition == "splatfacto") {
                EXPECT_EQ(m.value, 0.0);
            }
        }
    EXPECT_EQ(flip, 5);
    const bool correlated = std::any_of(a.agreement.begin(), a.agreement.end(),
                                        [](const study::RankAgreement& r) { return r.metric == "flip"; });
    EXPECT_TRUE(correlated);
    // A name the study does not know is refused, and the study is left as it was.
    std::ostringstream out2, err2;
    args[args.size() - 1] = "nonsense=" + dir + "/splatfacto";
    argv.clear();
    for (const auto& s : args) argv.push_back(s.c_str());
    EXPECT_NE(cli::run(static_cast<int>(argv.size()), argv.data(), out2, err2), 0);
    EXPECT_NE(err2.str().find("nonsense: not a condition of the study"), std::string::npos) << err2.str();
}

}  // namespace
}  // namespace mrc::eval
