#include "mrc/io/load.h"
#include "mrc/model/apply_transform.h"
#include "mrc/render/cpu_rasterizer.h"
#include "mrc/render/gl_context.h"
#include "mrc/render/renderer.h"
#include "mrc/render/sort.h"
#include "mrc/render/splat_math.h"
#include "mrc/sim/depth_scanner.h"
#include "mrc/sim/procedural_scene.h"
#include "mrc/sim/synthetic_reconstruction.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"
#include "test_helpers.h"

#include <algorithm>
#include <memory>
#include <numeric>

using namespace mrc;
using namespace mrc::render;

namespace {

View squareView(int size = 200) {
    View v;
    v.viewport = {0, 0, size, size};
    v.projection = perspective(90.0, 1.0, 0.1, 100.0);  // P00 = P11 = 1: fx = fy = size / 2
    return v;
}

// One context for the whole test program; null (and the GL tests skipped) where EGL is missing.
HeadlessGlContext* glContext() {
    static std::unique_ptr<HeadlessGlContext> context = [] {
        try {
            return std::make_unique<HeadlessGlContext>();
        } catch (const Error&) {
            return std::unique_ptr<HeadlessGlContext>();
        }
    }();
    return context.get();
}

GaussianCloud syntheticSplats(sim::SplatProfile profile, std::size_t n) {
    const TriangleMesh room = sim::proceduralScene("closet", 3);
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < room.vertexCount(); ++i) bounds.extend(room.vertex(i).cast<double>());
    const auto walk = sim::roomWalk(bounds, 1.6, 3.0, 0.15);
    sim::SyntheticReconstructionParams params;
    params.splats = n;
    params.min_sfm_scale = params.max_sfm_scale = 1.0;
    auto recon = sim::synthesizeSplats(room, walk, profile, params);
    GaussianCloud g = std::move(recon.splats);
    applyTransform(g, recon.world_to_sfm.inverse());  // back into the room's frame
    // Give the splats SH degree 2 with varied coefficients so that view dependence is exercised.
    GaussianCloud out;
    out.resize(g.size(), 2);
    out.means = g.means;
    out.log_scales = g.log_scales;
    out.rotations = g.rotations;
    out.opacity_logits = g.opacity_logits;
    out.sh_dc = g.sh_dc;
    Random random(5);
    for (float& c : out.sh_rest) c = static_cast<float>(random.normal(0.0, 0.15));
    return out;
}

}  // namespace

TEST(SplatMath, ProjectionMatchesHandComputedCovariances) {
    const View v = squareView();
    const Eigen::Matrix4f mv = Eigen::Matrix4f::Identity(), proj = v.projection.cast<float>();
    // Isotropic σ = 0.1 m at 2 m straight ahead: J = diag(100/2, 100/2), Σ2D = 50² · 0.01 = 25 (+0.3).
    ProjectedSplat p = projectSplat({0, 0, -2}, Eigen::Matrix3f::Identity() * 0.01f, mv, proj, 200, 200, false);
    ASSERT_TRUE(p.visible);
    EXPECT_NEAR(p.centre.x(), 100.0f, 1e-4);
    EXPECT_NEAR(p.centre.y(), 100.0f, 1e-4);
    EXPECT_NEAR(p.conic.x(), 1.0f / 25.3f, 1e-6);
    EXPECT_NEAR(p.conic.y(), 0.0f, 1e-7);
    EXPECT_FLOAT_EQ(p.radius, std::ceil(3.0f * std::sqrt(25.3f + std::sqrt(0.1f))));
    EXPECT_FLOAT_EQ(p.depth, 2.0f);
    // Off-axis at x = 0.5: J row 0 = (fx/z, 0, fx·x/z²) = (50, 0, 12.5); Σ = diag(0.04, 0.0025, 0.01).
    Eigen::Matrix3f sigma = Eigen::Vector3f(0.04f, 0.0025f, 0.01f).asDiagonal();
    p = projectSplat({0.5f, 0, -2}, sigma, mv, proj, 200, 200, false);
    const float a = 50.0f * 50.0f * 0.04f + 12.5f * 12.5f * 0.01f + 0.3f, c = 50.0f * 50.0f * 0.0025f + 0.3f;
    EXPECT_NEAR(p.conic.x(), c / (a * c), 1e-6);
    EXPECT_NEAR(p.conic.z(), a / (a * c), 1e-6);
    EXPECT_NEAR(p.centre.x(), 100.0f + 100.0f * 0.25f, 1e-3);
    // Antialiased: opacity × √(det Σ / det(Σ + 0.3 I)).
    p = projectSplat({0.5f, 0, -2}, sigma, mv, proj, 200, 200, true);
    EXPECT_NEAR(p.opacity_scale, std::sqrt(((a - 0.3f) * (c - 0.3f)) / (a * c)), 1e-5);
    // Far off-screen the Jacobian's x/z is clamped at 1.3 (NDC): the splat stays finite and culled.
    p = projectSplat({10.0f, 0, -2}, sigma, mv, proj, 200, 200, false);
    EXPECT_FALSE(p.visible);
    // Behind the camera: culled.
    EXPECT_FALSE(projectSplat({0, 0, 2}, sigma, mv, proj, 200, 200, false).visible);
}

TEST(SplatMath, ShEvaluationFollowsTheFormula) {
    const float dc[3] = {1.0f, 0.0f, -1.0f};
    std::vector<float> rest(15 * 3, 0.0f);
    const Eigen::Vector3f d = Eigen::Vector3f(0.3f, -0.5f, 0.8f).normalized();
    Eigen::Vector3f c = shColour(0, dc, nullptr, d);
    EXPECT_NEAR(c.x(), 0.5f + 0.28209479f, 1e-6);
    EXPECT_NEAR(c.z(), 0.5f - 0.28209479f, 1e-6);
    rest[1 * 3 + 0] = 1.0f;  // band 1, m = 0: C1 · z, red
    rest[5 * 3 + 1] = 1.0f;  // band 2, m = 0: C2[2] · (2z² - x² - y²), green
    rest[11 * 3 + 2] = 1.0f; // band 3, m = 0: C3[3] · z (2z² - 3x² - 3y²), blue
    c = shColour(3, dc, rest.data(), d);
    const float x = d.x(), y = d.y(), z = d.z();
    EXPECT_NEAR(c.x(), 0.5f + 0.28209479f + 0.48860251f * z, 1e-5);
    EXPECT_NEAR(c.y(), 0.5f + 0.31539157f * (2 * z * z - x * x - y * y), 1e-5);
    EXPECT_NEAR(c.z(), std::max(0.0f, 0.5f - 0.28209479f + 0.37317633f * z * (2 * z * z - 3 * x * x - 3 * y * y)), 1e-5);
    // Degree 1 ignores higher bands even when the buffer holds them.
    EXPECT_NEAR(shColour(1, dc, rest.data(), d).y(), 0.5f, 1e-6);
    // Colour ramp ends.
    EXPECT_TRUE(colourRamp(0.0f).isApprox(Eigen::Vector3f(0.267f, 0.005f, 0.329f)));
    EXPECT_TRUE(colourRamp(7.0f).isApprox(Eigen::Vector3f(0.992f, 0.906f, 0.145f)));
}

TEST(SplatSort, RadixSortIsCorrectAndStable) {
    Random random(3);
    std::vector<std::uint32_t> keys(300000);
    for (auto& k : keys) k = static_cast<std::uint32_t>(random.uniform() * 5000.0) * 977u;  // many equal keys
    std::vector<std::uint32_t> order, expected(keys.size());
    radixSortIndices(keys, order);
    std::iota(expected.begin(), expected.end(), 0u);
    std::stable_sort(expected.begin(), expected.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    EXPECT_EQ(order, expected);
    // Depth keys: far first, non-positive depths last.
    EXPECT_LT(backToFrontKey(10.0f), backToFrontKey(1.0f));
    EXPECT_LT(backToFrontKey(1.0f), backToFrontKey(0.999f));
    EXPECT_EQ(backToFrontKey(-1.0f), 0xFFFFFFFFu);
    radixSortIndices({}, order);
    EXPECT_TRUE(order.empty());
    // A sorter reused for a smaller input (its scratch buffers are larger) still sorts right.
    RadixSorter sorter;
    sorter.sort(keys, order);
    const std::vector<std::uint32_t> few = {5, 1, 5, 0};
    sorter.sort(few, order);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{3, 1, 0, 2}));
    sorter.sort(std::vector<std::uint32_t>{7}, order);
    EXPECT_EQ(order, std::vector<std::uint32_t>{0});
}

TEST(CpuRasterizer, MaskHidesAndDimsWithoutChangingTheRest) {
    GaussianCloud g;
    g.resize(2, 0);
    g.setSplat(0, {-0.3, 0, -2}, Eigen::Quaterniond::Identity(), {0.1, 0.1, 0.1}, 0.9, {1, 0, 0});
    g.setSplat(1, {0.3, 0, -2}, Eigen::Quaterniond::Identity(), {0.1, 0.1, 0.1}, 0.9, {0, 0, 1});
    const View v = squareView();
    SplatStyle style;
    const RenderImage both = renderSplatsCpu(g, Eigen::Matrix4d::Identity(), v, style);
    style.mask = {1, 0};
    const RenderImage hidden = renderSplatsCpu(g, Eigen::Matrix4d::Identity(), v, style);
    style.mask_effect = MaskEffect::Dim;
    const RenderImage dimmed = renderSplatsCpu(g, Eigen::Matrix4d::Identity(), v, style);
    const int left = 100 - 15, right = 100 + 15;  // splat centres: x = 100 ∓ 100·0.15
    EXPECT_GT(both.pixel(left, 100)[0], 200);
    EXPECT_EQ(hidden.pixel(left, 100)[0], 0);
    EXPECT_GT(dimmed.pixel(left, 100)[3], 5);  // still there, faint, and grey
    EXPECT_LT(dimmed.pixel(left, 100)[3], 40);
    EXPECT_GT(dimmed.pixel(left, 100)[0], 0);
    EXPECT_NEAR(dimmed.pixel(left, 100)[0], dimmed.pixel(left, 100)[1], 1);
    EXPECT_EQ(hidden.pixel(right, 100)[2], both.pixel(right, 100)[2]);
    style.mask_effect = MaskEffect::Highlight;
    style.highlight = {0, 1, 0};
    const RenderImage highlighted = renderSplatsCpu(g, Eigen::Matrix4d::Identity(), v, style);
    EXPECT_GT(highlighted.pixel(left, 100)[1], 200);  // the masked red splat drawn green
    SplatStyle faint;
    faint.opacity = 0.25f;
    const RenderImage faded = renderSplatsCpu(g, Eigen::Matrix4d::Identity(), v, faint);
    EXPECT_LT(faded.pixel(left, 100)[0], both.pixel(left, 100)[0] / 2);
    EXPECT_GT(faded.pixel(left, 100)[0], 20);
    faint.opacity = 1.5f;
    EXPECT_THROW(renderSplatsCpu(g, Eigen::Matrix4d::Identity(), v, faint), ParameterError);
    EXPECT_LT(highlighted.pixel(left, 100)[0], 30);
    style = {};
    style.mode = ColourMode::Scalar;
    style.scalar = {0.0f, 1.0f};
    EXPECT_THROW(renderSplatsCpu(g, Eigen::Matrix4d::Identity(), v, SplatStyle{ColourMode::Scalar}), ParameterError);
    const RenderImage mapped = renderSplatsCpu(g, Eigen::Matrix4d::Identity(), v, style);
    EXPECT_GT(mapped.pixel(right, 100)[0], 200);  // yellow end of the ramp
    EXPECT_GT(mapped.pixel(right, 100)[1], 180);
}

class GlRenderer : public ::testing::Test {
protected:
    void SetUp() override {
        if (!glContext()) GTEST_SKIP() << "no headless OpenGL (EGL surfaceless) context here";
        glContext()->makeCurrent();
        renderer_ = std::make_unique<Renderer>();
    }
    // Renders with both paths and returns the PSNR.
    double compare(const GaussianCloud& cloud, const View& view, const SplatStyle& style = {}, const std::string& name = "") {
        const ObjectId id = renderer_->upload(cloud);
        renderer_->setStyle(id, style);
        const RenderImage gpu = renderer_->renderToImage(view, Eigen::Vector3f(0.1f, 0.1f, 0.1f));
        const RenderImage cpu = renderSplatsCpu(cloud, Eigen::Matrix4d::Identity(), view, style, {Eigen::Vector3f(0.1f, 0.1f, 0.1f)});
        renderer_->remove(id);
        if (!name.empty()) {
            writePng(test::tempDir("render-" + name) + "/gpu.png", gpu);
            writePng(test::tempDir("render-" + name + "-cpu") + "/cpu.png", cpu);
        }
        std::size_t lit = 0;
        for (std::size_t i = 0; i < cpu.rgba.size(); i += 4) lit += cpu.rgba[i + 3] > 10;
        EXPECT_GT(lit, cpu.rgba.size() / 4 / 50) << "the test view shows almost nothing";
        const double psnr = psnrRgb(gpu, cpu);
        std::cout << "GL vs CPU reference: " << psnr << " dB\n";
        return psnr;
    }
    std::unique_ptr<Renderer> renderer_;
};

TEST_F(GlRenderer, MatchesTheCpuReferenceOnSharedFiles) {
    // Every shared 3DGS file, from a fixed (automatic) camera; the golden image is the CPU
    // reference's, made here rather than stored.
    MRC_REQUIRE_SHARED_DATA("gaussians");
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(test::sharedData("gaussians"))) files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 3u);
    for (const std::string& file : files) {
        const GaussianCloud cloud = std::get<GaussianCloud>(io::load(file).data);
        Eigen::AlignedBox3d bounds;
        for (std::size_t i = 0; i < cloud.size(); ++i) bounds.extend(cloud.mean(i).cast<double>());
        const View view = autoView(bounds, 320, 240, Eigen::Vector3d(0, -1, 0));
        EXPECT_GE(compare(cloud, view), 40.0) << file;
    }
}

TEST_F(GlRenderer, MatchesTheCpuReferenceOnAnisotropicAndRoundSplats) {
    for (const auto profile : {sim::SplatProfile::Mcmc, sim::SplatProfile::Standard}) {
        const GaussianCloud cloud = syntheticSplats(profile, 30000);
        View view;
        view.viewport = {0, 0, 320, 240};
        view.view = lookAt({0.4, 1.5, 0.5}, {2.5, 1.0, 2.5}, Eigen::Vector3d::UnitY());  // inside the room, looking across
        view.projection = perspective(70.0, 320.0 / 240.0, 0.05, 100.0);
        EXPECT_GE(compare(cloud, view), 40.0) << sim::toString(profile);
        SplatStyle style;
        style.mode = ColourMode::Scalar;
        style.scalar.resize(cloud.size());
        style.mask.resize(cloud.size());
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            style.scalar[i] = std::log10(cloud.anisotropy(i));
            style.mask[i] = i % 3 == 0;
        }
        style.scalar_min = -4.0f;
        style.scalar_max = 0.0f;
        EXPECT_GE(compare(cloud, view, style), 40.0) << sim::toString(profile) << " scalar + mask";
        style.mask_effect = MaskEffect::Highlight;
        EXPECT_GE(compare(cloud, view, style), 40.0) << sim::toString(profile) << " highlighted mask";
        SplatStyle see_through;  // the studio's opacity control for overlays
        see_through.opacity = 0.4f;
        see_through.mode = ColourMode::Tint;
        EXPECT_GE(compare(cloud, view, see_through), 40.0) << sim::toString(profile) << " tinted at 40 % opacity";
    }
}

TEST_F(GlRenderer, SortsOnlyWhenTheViewChanges) {
    const GaussianCloud cloud = syntheticSplats(sim::SplatProfile::Mcmc, 5000);
    const ObjectId id = renderer_->upload(cloud);
    View view = squareView(128);
    view.view = lookAt({0.4, 1.5, 0.5}, {2.5, 1.0, 2.5}, Eigen::Vector3d::UnitY());
    renderer_->renderToImage(view);
    EXPECT_TRUE(renderer_->lastFrame().sorted);
    EXPECT_GT(renderer_->lastFrame().splats_drawn, 0u);
    renderer_->renderToImage(view);
    EXPECT_FALSE(renderer_->lastFrame().sorted);
    renderer_->setModelTransform(id, Eigen::Affine3d(Eigen::Translation3d(0.01, 0, 0)).matrix());
    renderer_->renderToImage(view);
    EXPECT_TRUE(renderer_->lastFrame().sorted);  // moving the object re-sorts, without re-upload
    EXPECT_THROW(renderer_->setModelTransform(99, Eigen::Matrix4d::Identity()), ParameterError);
    SplatStyle bad;
    bad.mask = {1, 0};
    EXPECT_THROW(renderer_->setStyle(id, bad), ParameterError);
    EXPECT_THROW(renderer_->renderToImage(squareView(0)), ParameterError);
}

namespace {

// A square facing +z at depth `z`, `half` metres wide, one colour per vertex.
TriangleMesh square(float z, float half, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    TriangleMesh m;
    m.vertices.assign({-half, -half, z, half, -half, z, half, half, z, -half, half, z});
    for (int k = 0; k < 4; ++k) m.colors.insert(m.colors.end(), {r, g, b});
    m.faces.assign({0, 1, 2, 0, 2, 3});
    return m;
}

}  // namespace

TEST_F(GlRenderer, OpaqueGeometryAndSplatsShareTheDepthBuffer) {
    View view = squareView(100);
    GaussianCloud splat;
    splat.resize(1, 0);
    splat.setSplat(0, {0, 0, -3}, Eigen::Quaterniond::Identity(), {1.0, 1.0, 1.0}, 0.99, {0, 0, 1});
    const ObjectId blue = renderer_->upload(splat);
    const ObjectId wall = renderer_->upload(square(-2.0f, 0.2f, 255, 0, 0));  // in front of the splat, covering the centre
    render::GeometryStyle unlit;
    unlit.lit = false;
    renderer_->setStyle(wall, unlit);
    RenderImage image = renderer_->renderToImage(view);
    EXPECT_EQ(image.pixel(50, 50)[0], 255);  // the opaque wall hides the splat behind it
    EXPECT_EQ(image.pixel(50, 50)[2], 0);
    EXPECT_NEAR(image.depth[50 * 100 + 50], 2.0f, 1e-3);
    EXPECT_GT(image.pixel(50, 65)[2], 100);  // beside the wall (5 px half-width) the splat shows
    EXPECT_TRUE(std::isinf(image.depth[5 * 100 + 5]));
    // Behind the splat, the wall is covered by it (blended over).
    renderer_->setModelTransform(wall, Eigen::Affine3d(Eigen::Translation3d(0, 0, -2)).matrix());
    image = renderer_->renderToImage(view);
    EXPECT_GT(image.pixel(50, 50)[2], 200);
    EXPECT_LT(image.pixel(50, 50)[0], 30);
    EXPECT_NEAR(image.depth[50 * 100 + 50], 4.0f, 2e-3);
    renderer_->remove(blue);
    renderer_->remove(wall);
    EXPECT_THROW(renderer_->remove(wall), ParameterError);
}

TEST_F(GlRenderer, PointCloudsInPixelsOrMetresAndScalarColour) {
    View view = squareView(100);
    PointCloud points;
    points.addPoint({0, 0, -2});
    const ObjectId id = renderer_->upload(points);
    render::GeometryStyle style;
    style.mode = render::GeometryColour::Uniform;
    style.colour = {0, 1, 0};
    style.point_size = 9.0f;  // pixels: a disc of radius 4.5 around (50, 50)
    renderer_->setStyle(id, style);
    RenderImage image = renderer_->renderToImage(view);
    EXPECT_EQ(image.pixel(50, 50)[1], 255);
    EXPECT_EQ(image.pixel(53, 50)[1], 255);
    EXPECT_EQ(image.pixel(56, 50)[1], 0);
    style.point_size = 0.4f;  // metres at 2 m: 0.4 * 50 / 2 = 10 px wide
    style.point_size_in_metres = true;
    renderer_->setStyle(id, style);
    image = renderer_->renderToImage(view);
    EXPECT_EQ(image.pixel(54, 50)[1], 255);
    EXPECT_EQ(image.pixel(57, 50)[1], 0);
    style.mode = render::GeometryColour::Scalar;
    style.scalar = {1.0f};
    renderer_->setStyle(id, style);
    image = renderer_->renderToImage(view);
    EXPECT_GT(image.pixel(50, 50)[0], 240);  // the ramp's yellow end
    style.scalar = {1.0f, 2.0f};
    EXPECT_THROW(renderer_->setStyle(id, style), ParameterError);
    EXPECT_THROW(renderer_->setStyle(id, SplatStyle{}), ParameterError);  // not a splat object
}

TEST_F(GlRenderer, TexturedSharedMeshDraws) {
    MRC_REQUIRE_SHARED_DATA("meshes/assimp-BoxTextured.glb");
    const auto mesh = std::get<TriangleMesh>(io::load(test::sharedData("meshes/assimp-BoxTextured.glb")).data);
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) bounds.extend(mesh.vertex(i).cast<double>());
    renderer_->upload(mesh);
    const RenderImage image = renderer_->renderToImage(autoView(bounds, 160, 120));
    std::size_t covered = 0, coloured = 0;
    for (std::size_t i = 0; i < image.depth.size(); ++i) {
        covered += std::isfinite(image.depth[i]);
        const std::uint8_t* p = &image.rgba[4 * i];
        coloured += std::abs(int(p[0]) - int(p[2])) > 40;  // the texture's blue sky and green hills, not grey
    }
    EXPECT_GT(covered, image.depth.size() / 5);
    EXPECT_GT(coloured, covered / 10);
}

TEST_F(GlRenderer, StereoViewsSideBySideMatchSingleEyeRenders) {
    const GaussianCloud cloud = syntheticSplats(sim::SplatProfile::Standard, 20000);
    renderer_->upload(cloud);
    // Two eyes 64 mm apart with the asymmetric (inward-narrower) FOVs of a headset.
    const Eigen::Vector3d centre(0.4, 1.5, 0.5), target(2.5, 1.0, 2.5);
    const Eigen::Matrix4d centre_view = lookAt(centre, target, Eigen::Vector3d::UnitY());
    std::array<View, 2> eyes;
    for (int e = 0; e < 2; ++e) {
        const double side = e == 0 ? -0.032 : 0.032;
        eyes[e].view = Eigen::Affine3d(Eigen::Translation3d(-side, 0, 0)).matrix() * centre_view;
        const double inner = 0.80, outer = 0.90;  // half-angles, radians
        eyes[e].projection = e == 0 ? perspectiveFromFov(-outer, inner, -0.85, 0.8, 0.05, 100)
                                    : perspectiveFromFov(-inner, outer, -0.85, 0.8, 0.05, 100);
        eyes[e].viewport = {e * 160, 0, 160, 160};
    }
    const RenderImage both = renderer_->renderToImage(eyes, 320, 160);
    EXPECT_TRUE(renderer_->lastFrame().sorted);
    for (int e = 0; e < 2; ++e) {
        const RenderImage single = renderer_->renderToImage(eyes[e]);
        RenderImage half;
        half.width = half.height = 160;
        half.rgba.resize(160 * 160 * 4);
        for (int y = 0; y < 160; ++y) std::copy_n(both.pixel(e * 160, y), 160 * 4, half.pixel(0, y));
        // Only the depth order differs (centre eye against the eye's own): well above 40 dB.
        EXPECT_GE(psnrRgb(half, single), 40.0) << "eye " << e;
    }
    const RenderImage left = renderer_->renderToImage(eyes[0]), right = renderer_->renderToImage(eyes[1]);
    EXPECT_LT(psnrRgb(left, right), 30.0) << "the two eyes must see different images";
}

TEST(MaskLayer, AlphaFormulaWithAndWithoutInversion) {
    EXPECT_FLOAT_EQ(maskAlpha(0.25f, 0.0f), 0.25f);
    EXPECT_FLOAT_EQ(maskAlpha(0.25f, 1.0f), 0.75f);
    EXPECT_FLOAT_EQ(maskAlpha(0.25f, 0.5f), 0.5f);
    EXPECT_FLOAT_EQ(maskAlpha(1.0f, 0.0f), 1.0f);
    EXPECT_FLOAT_EQ(maskAlpha(1.0f, 1.0f), 0.0f);
}

TEST_F(GlRenderer, MaskLayerRevealsTheOtherLayerThroughItsTexture) {
    const View view = squareView(100);
    render::GeometryStyle unlit;
    unlit.lit = false;
    const ObjectId reconstruction = renderer_->upload(square(-3.0f, 10.0f, 255, 0, 0));
    const ObjectId revealed = renderer_->upload(square(-3.0f, 10.0f, 0, 255, 0));
    renderer_->setStyle(reconstruction, unlit);
    renderer_->setStyle(revealed, unlit);
    renderer_->setLayer(revealed, Layer::Revealed);
    EXPECT_EQ(renderer_->renderToImage(view).pixel(50, 50)[1], 0) << "without a mask the revealed layer stays hidden";

    // A plane mask over the left half of the view (x in [-2, 0] at 2 m), T = 64/255 everywhere.
    MaskLayer mask;
    mask.mesh = square(-2.0f, 2.0f, 0, 0, 0);
    mask.mesh.vertices[3] = mask.mesh.vertices[6] = 0.0f;  // right edge at x = 0
    mask.mesh.uvs.assign({0, 0, 1, 0, 1, 1, 0, 1});
    mask.texture = Image{2, 2, 1, std::vector<std::uint8_t>(4, 64), "test"};
    const float t = 64.0f / 255.0f;
    for (const float lambda : {0.0f, 1.0f}) {
        mask.lambda = lambda;
        renderer_->setMaskLayer(mask);
        const RenderImage image = renderer_->renderToImage(view);
        const float alpha = maskAlpha(t, lambda);
        EXPECT_NEAR(image.pixel(20, 50)[0], 255.0f * (1.0f - alpha), 1.5f) << "λ " << lambda;
        EXPECT_NEAR(image.pixel(20, 50)[1], 255.0f * alpha, 1.5f) << "λ " << lambda;
        EXPECT_EQ(image.pixel(80, 50)[0], 255) << "outside the mask only the reconstruction";
        EXPECT_EQ(image.pixel(80, 50)[1], 0);
        EXPECT_NEAR(image.depth[50 * 100 + 80], 3.0f, 2e-3);
    }
    // The headset's case: nothing on the revealed layer, so the output alpha opens to passthrough.
    renderer_->setVisible(revealed, false);
    mask.lambda = 0.0f;
    mask.texture = {};  // T = 1: fully cut away
    renderer_->setMaskLayer(mask);
    RenderImage image = renderer_->renderToImage(view);
    EXPECT_EQ(image.pixel(20, 50)[3], 0);
    EXPECT_EQ(image.pixel(80, 50)[3], 255);
    // Moving the slider moves the cut.
    renderer_->setMaskPose(Eigen::Affine3d(Eigen::Translation3d(2.0, 0, 0)).matrix());
    image = renderer_->renderToImage(view);
    EXPECT_EQ(image.pixel(20, 50)[3], 255);
    EXPECT_EQ(image.pixel(80, 50)[3], 0);
    renderer_->clearMaskLayer();
    EXPECT_EQ(renderer_->renderToImage(view).pixel(20, 50)[3], 255);

    MaskLayer bad = mask;
    bad.lambda = 2.0f;
    EXPECT_THROW(renderer_->setMaskLayer(bad), ParameterError);
    bad = mask;
    bad.mesh.faces.clear();
    EXPECT_THROW(renderer_->setMaskLayer(bad), ParameterError);
    bad = mask;
    bad.texture = Image{1, 1, 1, {128}, "test"};
    bad.mesh.uvs.clear();
    EXPECT_THROW(renderer_->setMaskLayer(bad), ParameterError);
    EXPECT_THROW(renderer_->setMaskPose(Eigen::Matrix4d::Identity()), ParameterError);
}

TEST_F(GlRenderer, GpuSortGivesTheCpuOrderAndAutoPicksByMeasurement) {
    if (!renderer_->hasGpuSort()) GTEST_SKIP() << "no compute shaders in this context";
    GaussianCloud cloud = syntheticSplats(sim::SplatProfile::Standard, 3000);
    // Equal depths and splats behind the eye, to exercise the tie-break and the culled tail.
    for (std::size_t i = 0; i < 300; ++i) std::copy_n(&cloud.means[0], 3, &cloud.means[3 * (i + 1)]);
    View view = squareView(128);
    view.view = lookAt({1.5, 1.5, 1.5}, {2.5, 1.0, 2.5}, Eigen::Vector3d::UnitY());  // part of the room behind
    const ObjectId id = renderer_->upload(cloud);
    renderer_->setSortBackend(SortBackend::Cpu);
    const RenderImage cpu = renderer_->renderToImage(view);
    EXPECT_EQ(renderer_->lastFrame().sort_backend, SortBackend::Cpu);
    renderer_->setSortBackend(SortBackend::Gpu);
    const RenderImage gpu = renderer_->renderToImage(view);
    EXPECT_EQ(renderer_->lastFrame().sort_backend, SortBackend::Gpu);
    EXPECT_EQ(psnrRgb(cpu, gpu), std::numeric_limits<double>::infinity()) << "the same order, so the same image";
    renderer_->setSortBackend(SortBackend::Auto);
    const RenderImage trial = renderer_->renderToImage(view);
    const FrameStats first = renderer_->lastFrame();
    EXPECT_TRUE(first.sorted);
    // The first Auto sort of an object measures both ways...
    ASSERT_GT(first.auto_gpu_estimate_ms, 0.0);
    ASSERT_GT(first.auto_cpu_ms, 0.0);
    EXPECT_EQ(psnrRgb(cpu, trial), std::numeric_limits<double>::infinity()) << "the trial frame is drawn in the CPU order";
    view.view = view.view * Eigen::Affine3d(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY())).matrix();
    renderer_->renderToImage(view);  // ...and the next one uses the faster of the two, without a new trial
    const SortBackend faster = first.auto_gpu_estimate_ms < first.auto_cpu_ms ? SortBackend::Gpu : SortBackend::Cpu;
    EXPECT_EQ(renderer_->lastFrame().sort_backend, faster);
    EXPECT_EQ(renderer_->lastFrame().auto_cpu_ms, 0.0);
    std::cout << "auto picked the " << (faster == SortBackend::Gpu ? "GPU" : "CPU") << " sort (GPU about "
              << first.auto_gpu_estimate_ms << " ms, CPU " << first.auto_cpu_ms << " ms)\n";
    renderer_->remove(id);
}
