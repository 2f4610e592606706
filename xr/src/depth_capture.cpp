#include "depth_capture.h"

#include "openxr_util.h"

#include "mrc/io/load.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

namespace mrc::xr {

DepthCapture::DepthCapture(XrInstance instance, XrSession session) : instance_(instance) {
    XrEnvironmentDepthProviderCreateInfoMETA info{XR_TYPE_ENVIRONMENT_DEPTH_PROVIDER_CREATE_INFO_META};
    check(instance, function<PFN_xrCreateEnvironmentDepthProviderMETA>(instance, "xrCreateEnvironmentDepthProviderMETA")(session, &info, &provider_),
          "xrCreateEnvironmentDepthProviderMETA");
    XrEnvironmentDepthSwapchainCreateInfoMETA sinfo{XR_TYPE_ENVIRONMENT_DEPTH_SWAPCHAIN_CREATE_INFO_META};
    check(instance, function<PFN_xrCreateEnvironmentDepthSwapchainMETA>(instance, "xrCreateEnvironmentDepthSwapchainMETA")(provider_, &sinfo, &swapchain_),
          "xrCreateEnvironmentDepthSwapchainMETA");
    XrEnvironmentDepthSwapchainStateMETA state{XR_TYPE_ENVIRONMENT_DEPTH_SWAPCHAIN_STATE_META};
    check(instance, function<PFN_xrGetEnvironmentDepthSwapchainStateMETA>(instance, "xrGetEnvironmentDepthSwapchainStateMETA")(swapchain_, &state),
          "xrGetEnvironmentDepthSwapchainStateMETA");
    width_ = state.width;
    height_ = state.height;
    auto enumerate = function<PFN_xrEnumerateEnvironmentDepthSwapchainImagesMETA>(instance, "xrEnumerateEnvironmentDepthSwapchainImagesMETA");
    uint32_t count = 0;
    check(instance, enumerate(swapchain_, 0, &count, nullptr), "xrEnumerateEnvironmentDepthSwapchainImagesMETA");
    std::vector<XrSwapchainImageOpenGLKHR> images(count, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
    check(instance, enumerate(swapchain_, count, &count, reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
          "xrEnumerateEnvironmentDepthSwapchainImagesMETA");
    for (const auto& i : images) images_.push_back(i.image);
}

DepthCapture::~DepthCapture() {
    if (worker_.valid()) worker_.wait();  // the scan file is written whole
    if (swapchain_) function<PFN_xrDestroyEnvironmentDepthSwapchainMETA>(instance_, "xrDestroyEnvironmentDepthSwapchainMETA")(swapchain_);
    if (provider_) function<PFN_xrDestroyEnvironmentDepthProviderMETA>(instance_, "xrDestroyEnvironmentDepthProviderMETA")(provider_);
}

void DepthCapture::begin() {
    if (scanning_) return;
    check(instance_, function<PFN_xrStartEnvironmentDepthProviderMETA>(instance_, "xrStartEnvironmentDepthProviderMETA")(provider_),
          "xrStartEnvironmentDepthProviderMETA");
    scanning_ = true;
    last_index_.reset();
    cloud_ = PointCloud();
    cells_.clear();
}

std::size_t DepthCapture::update(XrSpace stage, XrTime display_time) {
    if (!scanning_) return cloud_.size();
    XrEnvironmentDepthImageAcquireInfoMETA acquire{XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_ACQUIRE_INFO_META};
    acquire.space = stage;
    acquire.displayTime = display_time;
    XrEnvironmentDepthImageMETA image{XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_META};
    const XrResult r = function<PFN_xrAcquireEnvironmentDepthImageMETA>(instance_, "xrAcquireEnvironmentDepthImageMETA")(provider_, &acquire, &image);
    if (r != XR_SUCCESS || (last_index_ && *last_index_ == image.swapchainIndex)) return cloud_.size();  // nothing new yet
    last_index_ = image.swapchainIndex;
    const bool infinite = !(image.farZ > image.nearZ) || std::isinf(image.farZ);
    std::vector<float> depth(static_cast<std::size_t>(width_) * height_);
    for (int eye : {0, 1}) {
        glGetTextureSubImage(images_[image.swapchainIndex], 0, 0, 0, eye, static_cast<GLsizei>(width_), static_cast<GLsizei>(height_), 1,
                             GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(depth.size() * sizeof(float)), depth.data());
        const XrFovf& f = image.views[eye].fov;
        const Eigen::Isometry3d pose = isometry(image.views[eye].pose);
        const double tl = std::tan(f.angleLeft), tr = std::tan(f.angleRight), td = std::tan(f.angleDown), tu = std::tan(f.angleUp);
        for (std::uint32_t y = 0; y < height_; y += 2)  // every other row and column: the 2 cm grid keeps one per cell anyway
            for (std::uint32_t x = 0; x < width_; x += 2) {
                const double d = depth[static_cast<std::size_t>(y) * width_ + x];
                if (!(d < 1.0) || d <= 0.0) continue;  // no return
                // Window depth to eye z: an infinite far plane gives z = near / (1 - d).
                const double n = image.nearZ, fz = image.farZ;
                const double z = infinite ? n / (1.0 - d) : (2.0 * n * fz) / ((fz + n) - (2.0 * d - 1.0) * (fz - n));
                const Eigen::Vector3d p = pose * (Eigen::Vector3d(tl + (x + 0.5) / width_ * (tr - tl), td + (y + 0.5) / height_ * (tu - td), -1.0) * z);
                const auto cell = [&](double v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / kCellM)) & 0x1FFFFF); };
                const std::uint64_t key = cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42);
                if (cloud_.size() >= kMaxPoints || !cells_.insert(key).second) continue;
                cloud_.addPoint(p.cast<float>());
            }
    }
    return cloud_.size();
}

void DepthCapture::finish(const std::filesystem::path& folder, std::shared_ptr<const AssetData> source) {
    if (!scanning_) return;
    scanning_ = false;
    function<PFN_xrStopEnvironmentDepthProviderMETA>(instance_, "xrStopEnvironmentDepthProviderMETA")(provider_);
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    const std::filesystem::path file = folder / ("headset-scan-" + std::string(stamp) + "-" + std::to_string(++scans_) + ".ply");
    worker_ = std::async(std::launch::async, [file, cloud = std::move(cloud_), source]() mutable {
        ScanOutcome outcome;
        outcome.file = file;
        outcome.points = cloud.size();
        try {
            std::filesystem::create_directories(file.parent_path());
            io::save(file.string(), AssetData(cloud));
            outcome.quest_file = std::filesystem::path(file).replace_extension(".bin");
            io::save(outcome.quest_file.string(), AssetData(cloud), "quest-scan");
            if (source) {
                outcome.result = registration::registerAssets(*source, cloud);
                outcome.registered = true;
            }
        } catch (const std::exception& e) {
            outcome.error = e.what();
        }
        return outcome;
    });
    cloud_ = PointCloud();
    cells_.clear();
}

std::optional<ScanOutcome> DepthCapture::takeOutcome() {
    if (!worker_.valid() || worker_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
    return worker_.get();
}

}  // namespace mrc::xr
