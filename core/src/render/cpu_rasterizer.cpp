#include "mrc/render/cpu_rasterizer.h"

#include "mrc/render/sort.h"
#include "splat_prepare.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrc::render {

RenderImage renderSplatsCpu(const GaussianCloud& cloud, const Eigen::Matrix4d& model, const View& view, const SplatStyle& style,
                            const CpuRenderOptions& options) {
    detail::checkStyle(cloud.size(), style);
    const int width = view.viewport.width, height = view.viewport.height;
    RenderImage image;
    image.width = width;
    image.height = height;
    image.rgba.assign(static_cast<std::size_t>(width) * height * 4, 0);
    image.depth.assign(static_cast<std::size_t>(width) * height, std::numeric_limits<float>::infinity());
    if (width <= 0 || height <= 0) return image;

    // 1. Project and colour every splat for this view.
    const Eigen::Matrix4f model_view = (view.view * model).cast<float>();
    const Eigen::Matrix4f projection = view.projection.cast<float>();
    const Eigen::Vector3f eye_in_model = (model.inverse() * view.eyePosition().homogeneous()).head<3>().cast<float>();
    std::vector<detail::PreparedSplat> splats(cloud.size());
    tbb::parallel_for(std::size_t(0), cloud.size(), [&](std::size_t i) {
        detail::PreparedSplat& s = splats[i];
        s.opacity = detail::styledOpacity(cloud, i, style);
        if (s.opacity <= 0.0f) return;
        s.projected = projectSplat(cloud.mean(i), cloud.covariance(i), model_view, projection, static_cast<float>(width),
                                   static_cast<float>(height), cloud.antialiased);
        if (!s.projected.visible) return;
        s.opacity *= s.projected.opacity_scale;
        s.colour = detail::styledColour(cloud, i, style, eye_in_model);
    });

    // 2. Order by centre depth, back to front, exactly as the GL renderer does; composite front to back.
    std::vector<std::uint32_t> keys(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
        keys[i] = splats[i].projected.visible && splats[i].opacity > 0.0f ? backToFrontKey(splats[i].projected.depth) : 0xFFFFFFFFu;
    std::vector<std::uint32_t> order;
    radixSortIndices(keys, order);
    std::size_t visible = 0;
    while (visible < order.size() && keys[order[visible]] != 0xFFFFFFFFu) ++visible;

    // 3. Bin into 16 x 16 tiles (front to back within each), then shade the tiles in parallel.
    constexpr int kTile = 16;
    const int tiles_x = (width + kTile - 1) / kTile, tiles_y = (height + kTile - 1) / kTile;
    std::vector<std::vector<std::uint32_t>> bins(static_cast<std::size_t>(tiles_x) * tiles_y);
    for (std::size_t k = visible; k-- > 0;) {
        const std::uint32_t i = order[k];
        const ProjectedSplat& p = splats[i].projected;
        const int x0 = std::max(0, static_cast<int>(std::floor((p.centre.x() - p.radius) / kTile)));
        const int x1 = std::min(tiles_x - 1, static_cast<int>(std::floor((p.centre.x() + p.radius) / kTile)));
        const int y0 = std::max(0, static_cast<int>(std::floor((p.centre.y() - p.radius) / kTile)));
        const int y1 = std::min(tiles_y - 1, static_cast<int>(std::floor((p.centre.y() + p.radius) / kTile)));
        for (int ty = y0; ty <= y1; ++ty)
            for (int tx = x0; tx <= x1; ++tx) bins[static_cast<std::size_t>(ty) * tiles_x + tx].push_back(i);
    }
    tbb::parallel_for(std::size_t(0), bins.size(), [&](std::size_t tile) {
        const int tx = static_cast<int>(tile % tiles_x), ty = static_cast<int>(tile / tiles_x);
        for (int y = ty * kTile; y < std::min(height, (ty + 1) * kTile); ++y)
            for (int x = tx * kTile; x < std::min(width, (tx + 1) * kTile); ++x) {
                const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;  // window coordinates
                double transmittance = 1.0;
                Eigen::Vector3d colour = Eigen::Vector3d::Zero();
                for (const std::uint32_t i : bins[tile]) {
                    const detail::PreparedSplat& s = splats[i];
                    const float dx = px - s.projected.centre.x(), dy = py - s.projected.centre.y();
                    if (std::abs(dx) > s.projected.radius || std::abs(dy) > s.projected.radius) continue;  // outside its quad
                    const float alpha = std::min(kMaxAlpha, s.opacity * gaussianFalloff(s.projected.conic, dx, dy));
                    if (alpha < kMinAlpha) continue;
                    colour += transmittance * alpha * s.colour.cast<double>();
                    transmittance *= 1.0 - alpha;
                }
                colour += transmittance * options.background.cast<double>();
                std::uint8_t* out = image.pixel(x, height - 1 - y);  // rows run top to bottom
                for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(std::lround(std::clamp(colour[c], 0.0, 1.0) * 255.0));
                out[3] = static_cast<std::uint8_t>(std::lround(std::clamp(1.0 - transmittance, 0.0, 1.0) * 255.0));
            }
    });
    return image;
}

}  // namespace mrc::render
