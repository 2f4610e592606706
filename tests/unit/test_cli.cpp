#include "mrc/cli/cli.h"
#include "mrc/document/registration_document.h"
#include "mrc/io/ply_formats.h"
#include "mrc/model/scene.h"
#include "mrc/sample/sample_scene.h"
#include "test_helpers.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace {

struct CliResult {
    int status;
    std::string out, err;
};

CliResult runCli(std::vector<std::string> args) {
    args.insert(args.begin(), "mrcompare");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    std::ostringstream out, err;
    const int status = mrc::cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
    return {status, out.str(), err.str()};
}

int lineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST(Cli, VersionAndHelp) {
    const auto version = runCli({"--version"});
    EXPECT_EQ(version.status, 0);
    EXPECT_NE(version.out.find("mrcompare 0."), std::string::npos);
    const auto help = runCli({"info", "--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("files"), std::string::npos);
}

TEST(Cli, UnknownSubcommandIsOneClearLine) {
    const auto r = runCli({"regster", "a.ply"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lineCount(r.err), 1);
    EXPECT_NE(r.err.find("unknown command 'regster'"), std::string::npos) << r.err;
}

TEST(Cli, MissingFileNamesTheFile) {
    const auto r = runCli({"info", "/nonexistent/room.ply"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(lineCount(r.err), 1);
    EXPECT_NE(r.err.find("/nonexistent/room.ply"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST(Cli, TruncatedPlyNamesFileAndOffset) {
    const std::string dir = mrc::test::tempDir("cli_trunc");
    mrc::PointCloud cloud;
    for (int i = 0; i < 100; ++i) cloud.addPoint({float(i), 0, 0});
    mrc::io::writePlyPointCloud(dir + "/full.ply", cloud);
    std::ifstream in(dir + "/full.ply", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    mrc::test::writeText(dir + "/cut.ply", bytes.substr(0, bytes.size() - 100));
    const auto r = runCli({"info", dir + "/cut.ply"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("cut.ply: byte "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
}

TEST(Cli, InfoJsonForGoodAndBadFiles) {
    const std::string dir = mrc::test::tempDir("cli_json");
    mrc::PointCloud cloud;
    cloud.addPoint({0, 0, 0});
    cloud.addPoint({1, 2, 3});
    mrc::io::writePlyPointCloud(dir + "/a.ply", cloud);
    mrc::test::writeText(dir + "/b.ply", "not a ply");
    const auto r = runCli({"info", "--json", dir + "/a.ply", dir + "/b.ply"});
    EXPECT_EQ(r.status, 1);  // one file failed
    const auto json = nlohmann::json::parse(r.out);
    ASSERT_EQ(json.size(), 1u);
    EXPECT_EQ(json[0]["count"], 2);
    EXPECT_EQ(json[0]["bounds"]["max"][2], 3.0);
    EXPECT_NE(r.err.find("b.ply"), std::string::npos);
}

TEST(Cli, NoArgumentsIsAUsageError) {
    const auto r = runCli({});
    EXPECT_EQ(r.status, 2);
    EXPECT_FALSE(r.err.empty());
}

TEST(Cli, DemoWritesAndDescribesTheSample) {
    const std::string dir = mrc::test::tempDir("cli_demo");
    const auto r = runCli({"demo", "--out", dir, "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json["scan"]["count"], 60000);
    EXPECT_EQ(json["reconstruction"]["count"], 40000);
    EXPECT_EQ(json["reconstruction"]["sh_degree"], 1);
    EXPECT_LT(json["reconstruction"]["anisotropy"]["median"].get<double>(), 0.2);
    EXPECT_TRUE(std::filesystem::exists(dir + "/ground_truth.json"));
}

TEST(Cli, ConvertBetweenFormatsWithOptions) {
    const std::string dir = mrc::test::tempDir("cli_convert");
    mrc::sample::SampleSceneParams params;
    params.scan_points = 500;
    params.splats = 300;
    const auto files = mrc::sample::writeSampleScene(mrc::sample::generateSampleScene(params), dir);
    auto r = runCli({"convert", files.reconstruction, dir + "/r.spz", "--write-option", "version=3"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = runCli({"convert", "--json", dir + "/r.spz", dir + "/r.splat"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["output"]["count"], 300);
    r = runCli({"convert", files.scan, dir + "/s.pcd", "--write-option", "encoding=binary_compressed"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = runCli({"convert", files.scan, dir + "/s.spz"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("no exporter writes a point_cloud"), std::string::npos) << r.err;
    r = runCli({"convert", files.scan, dir + "/s.pcd", "--write-option", "level=9"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("has no option 'level'"), std::string::npos) << r.err;
    // Splats to a point-only format: their centres. An unknown exporter lists the ones there are.
    r = runCli({"convert", dir + "/r.spz", dir + "/centres.pcd"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("300 point_cloud elements (the splats' centres"), std::string::npos) << r.out;
    r = runCli({"convert", dir + "/r.spz", dir + "/x.ply", "--to", "nope"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("(exporters: ply-point-cloud, ply-mesh, obj, inria-ply"), std::string::npos) << r.err;
    r = runCli({"convert", files.scan, dir + "/s.spz"});
    EXPECT_NE(r.err.find("a point_cloud can be written as .ply (ply-point-cloud)"), std::string::npos) << r.err;
}

TEST(Cli, RegisterWritesResultAndAlignedSource) {
    const std::string dir = mrc::test::tempDir("cli_register");
    mrc::sample::SampleSceneParams params;
    params.scan_points = 30000;
    params.splats = 20000;
    const auto scene = mrc::sample::generateSampleScene(params);
    const auto files = mrc::sample::writeSampleScene(scene, dir);
    auto r = runCli({"register", files.reconstruction, files.scan, "--out", dir + "/result.json", "--aligned",
                     dir + "/aligned.ply"});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.out.rfind("VALID registration of ", 0), 0u) << r.out;
    std::ifstream in(dir + "/result.json");
    const auto json = nlohmann::json::parse(in);
    EXPECT_EQ(json["schema"], "mrcompare.registration/1");
    EXPECT_EQ(json["source"]["format"], "ply");
    EXPECT_EQ(json["source"]["content_hash"].get<std::string>().rfind("xxh3-128:", 0), 0u);
    const mrc::Transform found = mrc::transformFromJson(json["transform"]);
    EXPECT_LT(found.rotationErrorDegrees(scene.reconstruction_to_scan), 0.3);
    // Our PLY states its splats' axes ("Vertical axis: y"), so the reconstruction reads back upright
    // and the document says how each file came into the world.
    EXPECT_EQ(json["source"]["import"]["up_axis"], "+y") << json["source"].dump();
    EXPECT_EQ(json["source"]["import"]["up_reason"], "the file states +y");
    EXPECT_LT(mrc::transformFromJson(json["file_frame_transform"]).rotationErrorDegrees(found), 1e-9);
    EXPECT_TRUE(std::filesystem::exists(dir + "/aligned.ply"));
    EXPECT_TRUE(json.contains("residuals")) << "the residual summary the studio exports";
    EXPECT_EQ(json["anchor"]["kind"], "scan_frame");

    // The anchored export on the command line: a spatial anchor, its up axis, the side files.
    r = runCli({"register", files.reconstruction, files.scan, "--anchor", "lab:0f8fad5b-d9cb-469f-a165-70867728950e", "--up", "+z", "--unity",
                "--matrix", "--out", dir + "/lab.registration.json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto anchored = nlohmann::json::parse(std::ifstream(dir + "/lab.registration.json"));
    EXPECT_EQ(anchored["anchor"], nlohmann::json({{"kind", "spatial_anchor"}, {"name", "lab"}, {"uuid", "0f8fad5b-d9cb-469f-a165-70867728950e"},
                                                  {"up_axis", "+z"}}));
    for (const char* side : {"/lab.unity.json", "/lab.matrix.txt"}) {
        ASSERT_TRUE(std::filesystem::exists(dir + side)) << side;
        EXPECT_LT(mrc::document::readTransformFile(dir + side).rotationErrorDegrees(found), 1e-6) << side << " reads back to the result";
    }
    // An existing result re-anchored: the same transform, the new anchor.
    r = runCli({"export", dir + "/result.json", "--anchor", "hall", "--out", dir + "/hall.registration.json", "--matrix"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto hall = nlohmann::json::parse(std::ifstream(dir + "/hall.registration.json"));
    EXPECT_EQ(hall["anchor"]["name"], "hall");
    EXPECT_EQ(hall["transform"], json["transform"]);
    EXPECT_TRUE(std::filesystem::exists(dir + "/hall.matrix.txt"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/hall.unity.json")) << "only the side files asked for";
    // Bad anchors and misplaced flags: a message, nothing written.
    r = runCli({"export", dir + "/result.json", "--anchor", "lab:not-a-uuid", "--out", dir + "/bad.registration.json"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("not-a-uuid"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad.registration.json"));
    r = runCli({"export", dir + "/aligned.ply", "--anchor", "lab", "--out", dir + "/bad.registration.json"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("aligned.ply"), std::string::npos) << r.err;
    r = runCli({"register", files.reconstruction, files.scan, "--unity"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("give --out"), std::string::npos) << r.err;
    r = runCli({"export", dir + "/result.json", "--anchor", "lab", "--up", "up", "--out", dir + "/bad.registration.json"});
    EXPECT_EQ(r.status, 2);
    // Fine-only from a start 5 cm and 1° off the truth: it must use that start and land on the
    // truth (from identity the same run slides 0.45 m, see test_pose_constraint.cpp).
    const mrc::Transform start =
        mrc::Transform::fromQuaternionTranslation(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d::UnitY())),
                                                  Eigen::Vector3d(0.04, 0.0, -0.03)) *
        scene.reconstruction_to_scan;
    mrc::test::writeText(dir + "/start.json", nlohmann::json{{"transform", mrc::toJson(start)}}.dump());
    r = runCli({"register", files.reconstruction, files.scan, "--coarse", "none", "--initial", dir + "/start.json",
                "--fine", "gicp", "--max-correspondence", "0.3", "--fitness-distance", "0.1", "--out", dir + "/fine.json"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    std::ifstream fine_in(dir + "/fine.json");
    const auto fine = nlohmann::json::parse(fine_in);
    EXPECT_DOUBLE_EQ(fine["parameters"]["fine"]["max_correspondence_m"].get<double>(), 0.3);
    EXPECT_DOUBLE_EQ(fine["parameters"]["fitness_distance_m"].get<double>(), 0.1);
    const mrc::Transform refined = mrc::transformFromJson(fine["transform"]);
    EXPECT_LT(refined.translationErrorMetres(scene.reconstruction_to_scan), 0.01);
    EXPECT_LT(refined.rotationErrorDegrees(scene.reconstruction_to_scan), 0.2);
    EXPECT_GT(start.translationErrorMetres(scene.reconstruction_to_scan), 0.04);
    EXPECT_EQ(fine["verdict"]["status"], "valid");
    // Without the start, the fine stage alone slides along the walls: never VALID. (The verdict's
    // turn search finds the room again from there; --no-turns leaves the slide to the slide check.)
    r = runCli({"register", files.reconstruction, files.scan, "--coarse", "none", "--fine", "gicp", "--max-correspondence",
                "0.3", "--fitness-distance", "0.1", "--no-turns", "--out", dir + "/slid.json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_EQ(r.out.find("VALID registration"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.rfind("DOUBTFUL registration of ", 0), 0u) << r.out;
    // Its report says so in its headline.
    r = runCli({"report", dir + "/slid.json", "--html", dir + "/slid.html"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream slid_html(dir + "/slid.html");
    const std::string html((std::istreambuf_iterator<char>(slid_html)), {});
    EXPECT_NE(html.find("Doubtful: the pose may be wrong"), std::string::npos);
    // A start given to a coarse stage that cannot take one is refused, not dropped.
    r = runCli({"register", files.reconstruction, files.scan, "--initial", dir + "/start.json"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--initial"), std::string::npos) << r.err;
    // The global --json on report prints JSON.
    r = runCli({"report", "--json", dir + "/result.json", "--html", dir + "/report.html"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["html"], dir + "/report.html");
    {
        // The parameters page lists the stages that ran, τ's -1 as auto; the residual map has its scale.
        std::ifstream report_in(dir + "/report.html");
        const std::string report((std::istreambuf_iterator<char>(report_in)), {});
        EXPECT_NE(report.find("auto (the median ρ: "), std::string::npos);
        EXPECT_NE(report.find("tls.noise_bound_m"), std::string::npos);
        EXPECT_EQ(report.find("ransac.iterations"), std::string::npos);  // RANSAC did not run
        EXPECT_EQ(report.find("-1.0"), std::string::npos);
        EXPECT_NE(report.find("dashed: 1, 2 cm"), std::string::npos);    // 5 cm is the range's end, not a drawn mark
    }
    r = runCli({"register", files.reconstruction, files.scan, "--fitness-distance", "0"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--fitness-distance must be positive"), std::string::npos) << r.err;
    r = runCli({"register", files.reconstruction, files.scan, "--tau", "2"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--tau"), std::string::npos);
    r = runCli({"register", files.reconstruction, files.scan, "--coarse", "magic"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown coarse method"), std::string::npos) << r.err;
}

// `study fit` on R ordinal's wine data: R's summary(clmm) numbers, JSON with every estimate, and
// bad tables refused by name.
TEST(Cli, StudyFitPrintsTheWineModelAsRDoes) {
    MRC_REQUIRE_SHARED_DATA("study/wine.csv");
    const std::string wine = mrc::test::sharedData("study/wine.csv");
    auto r = runCli({"study", "fit", wine, "--response", "rating", "--fixed", "temp,contact", "--random", "judge", "--pairwise", "temp"});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("fitted with the Laplace approximation"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("tempwarm             3.0630     0.5954"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("cold - warm"), std::string::npos) << r.out;
    r = runCli({"--json", "study", "fit", wine, "--response", "rating", "--fixed", "temp,contact", "--random", "judge", "--nagq", "10"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["log_likelihood"].get<double>(), -81.53246071, 1e-6);
    EXPECT_NEAR(j["coefficients"][0]["estimate"].get<double>(), 3.061897379, 1e-5);
    EXPECT_EQ(j["response_levels"].size(), 5u);
    EXPECT_NEAR(j["wald_type2"][1]["chi_square"].get<double>(), std::pow(1.833431 / 0.512172, 2), 0.01);
    // Without --random: the clm.
    r = runCli({"--json", "study", "fit", wine, "--response", "rating", "--fixed", "temp,contact"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NEAR(nlohmann::json::parse(r.out)["log_likelihood"].get<double>(), -86.49192337, 1e-6);
    // Bad input: a column the table lacks (named, with the ones it has), a constant term, quadrature without a group.
    r = runCli({"study", "fit", wine, "--response", "score", "--fixed", "temp"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("no column 'score'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("rating"), std::string::npos) << r.err;
    r = runCli({"study", "fit", wine, "--response", "rating", "--fixed", "temp", "--nagq", "5"});
    EXPECT_EQ(r.status, 2);
    const std::string dir = mrc::test::tempDir("cli_study_fit");
    mrc::test::writeText(dir + "/one.csv", "rating,room\n1,a\n2,a\n\"3\",a\n");
    r = runCli({"study", "fit", dir + "/one.csv", "--response", "rating", "--fixed", "room"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("takes one value only"), std::string::npos) << r.err;
    mrc::test::writeText(dir + "/ragged.csv", "rating,room\n1,a\n2\n");
    r = runCli({"study", "fit", dir + "/ragged.csv", "--response", "rating", "--fixed", "room"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err;
}
