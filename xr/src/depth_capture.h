// On-the-fly scanning (the paper's real-time-scan target): where the runtime offers
// XR_META_environment_depth, while the user holds the right trigger every new depth image (both
// eyes) becomes points in STAGE, one per 2 cm cell (the target density filter's grid). On release
// the scan is written (PLY) and the shown reconstruction registered to it with the core pipeline,
// both on a worker thread; the frame loop only collects the result.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/model/scene.h"
#include "mrc/registration/pipeline.h"

#include "openxr_extensions.h"
#include "openxr_gl.h"

#include <filesystem>
#include <future>
#include <optional>
#include <string>
#include <unordered_set>

namespace mrc::xr {

struct ScanOutcome {
    std::filesystem::path file;        // the scan written (PLY)
    std::filesystem::path quest_file;  // and in the Quest scan format (.bin, Unity axes), as a headset app would write it
    std::size_t points = 0;
    bool registered = false;  // false when there was nothing to register (a preview)
    registration::RegistrationResult result;
    std::string error;  // writing or registering failed
};

class DepthCapture {
public:
    static constexpr double kCellM = 0.02;
    static constexpr std::size_t kMaxPoints = 400000;
    // Throws XrFailure when the runtime refuses the provider.
    DepthCapture(XrInstance instance, XrSession session);
    ~DepthCapture();
    DepthCapture(const DepthCapture&) = delete;
    DepthCapture& operator=(const DepthCapture&) = delete;

    void begin();  // starts the provider and a new scan
    // One frame while scanning: takes the newest depth image if it is new. Returns the points so far.
    std::size_t update(XrSpace stage, XrTime display_time);
    // Ends the scan: writes it into `folder` and registers `source` (when given) to it, on a worker thread.
    void finish(const std::filesystem::path& folder, std::shared_ptr<const AssetData> source);
    bool scanning() const { return scanning_; }
    bool registering() const { return worker_.valid(); }
    std::optional<ScanOutcome> takeOutcome();  // once the worker is done

private:
    XrInstance instance_;
    XrEnvironmentDepthProviderMETA provider_ = XR_NULL_HANDLE;
    XrEnvironmentDepthSwapchainMETA swapchain_ = XR_NULL_HANDLE;
    std::vector<unsigned> images_;
    std::uint32_t width_ = 0, height_ = 0;
    bool scanning_ = false;
    std::optional<std::uint32_t> last_index_;
    PointCloud cloud_;
    std::unordered_set<std::uint64_t> cells_;
    std::future<ScanOutcome> worker_;
    int scans_ = 0;
};

}  // namespace mrc::xr
