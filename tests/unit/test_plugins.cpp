#include "mrc/io/load.h"
#include "mrc/plugin/loader.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

#include <cstdlib>

using namespace mrc;

TEST(Plugins, BuiltinsAreRegistered) {
    auto& registry = plugin::Registry::global();
    EXPECT_NE(registry.importer("ply"), nullptr);
    EXPECT_NE(registry.exporter("inria-ply"), nullptr);
    EXPECT_NE(registry.imageMetric("psnr"), nullptr);
    EXPECT_NE(registry.coarseEstimator("tls-clique"), nullptr);
    EXPECT_NE(registry.fineEstimator("vgicp"), nullptr);
    EXPECT_NE(registry.fineEstimator("icp"), nullptr);
    // A registry component runs with its documented defaults and validates its parameters.
    const auto tls = registry.coarseEstimator("tls-clique");
    plugin::ParameterValues bad;
    bad.set("noise_bound_m", -1.0);
    EXPECT_THROW(plugin::validate(tls->name(), tls->parameters(), bad), ParameterError);
    EXPECT_EQ(registry.importer("no-such-format"), nullptr);
}

TEST(Plugins, DuplicateNamesAreRefused) {
    plugin::Registry registry;
    plugin::registerBuiltins(registry);
    EXPECT_THROW(plugin::registerBuiltins(registry), ParameterError);
}

TEST(Plugins, PtsPluginLoadsFromDiskAndReadsAndWrites) {
    const std::string plugin_file = std::string(MRC_PLUGIN_DIR) + "/mrc_format_pts.so";
    ASSERT_TRUE(std::filesystem::exists(plugin_file)) << plugin_file;
    plugin::Registry registry;
    plugin::registerBuiltins(registry);
    const plugin::PluginLoadReport report = plugin::loadPlugins(MRC_PLUGIN_DIR, registry);
    ASSERT_TRUE(report.errors.empty()) << report.errors.front();
    ASSERT_EQ(report.loaded.size(), 1u);
    EXPECT_EQ(report.loaded[0].name, "pts");
    ASSERT_NE(registry.importer("pts"), nullptr);

    const std::string dir = test::tempDir("plugin_pts");
    test::writeText(dir + "/scan.pts", "2\n1.0 2.0 3.0 -100 255 0 0\n4.0 5.0 6.0 200 0 255 0\n1\n7 8 9 0 1 2 3\n");
    const io::LoadResult loaded = io::load(dir + "/scan.pts", {}, registry);
    EXPECT_EQ(loaded.format, "pts");
    const auto& cloud = std::get<PointCloud>(loaded.data);
    ASSERT_EQ(cloud.size(), 3u);
    EXPECT_EQ(cloud.position(2), Eigen::Vector3f(7, 8, 9));
    EXPECT_EQ(cloud.colors[4], 255);
    EXPECT_EQ(cloud.findScalarField("intensity")->values[0], -100.0f);

    io::save(dir + "/copy.pts", loaded.data, {}, {}, registry);
    const PointCloud back = std::get<PointCloud>(io::load(dir + "/copy.pts", {}, registry).data);
    EXPECT_EQ(back.positions, cloud.positions);
    EXPECT_EQ(back.colors, cloud.colors);

    test::writeText(dir + "/short.pts", "5\n1 2 3\n");
    EXPECT_THROW(io::load(dir + "/short.pts", {}, registry), FileError);
}

TEST(Plugins, BrokenPluginFilesAreReportedNotFatal) {
    const std::string dir = test::tempDir("plugin_broken");
    test::writeText(dir + "/garbage.so", "this is not an ELF file");
    plugin::Registry registry;
    const plugin::PluginLoadReport report = plugin::loadPlugins(dir, registry);
    EXPECT_TRUE(report.loaded.empty());
    ASSERT_EQ(report.errors.size(), 1u);
    EXPECT_NE(report.errors[0].find("garbage.so"), std::string::npos);
}

TEST(Plugins, DefaultFoldersIncludePluginPathVariable) {
    ::setenv("MRC_PLUGIN_PATH", "/opt/a:/opt/b", 1);
    const auto folders = plugin::defaultPluginFolders();
    ::unsetenv("MRC_PLUGIN_PATH");
    ASSERT_GE(folders.size(), 3u);
    EXPECT_EQ(folders[folders.size() - 2], "/opt/a");
    EXPECT_EQ(folders.back(), "/opt/b");
    EXPECT_NE(folders.front().find("lib/mrcompare/plugins"), std::string::npos);
}
