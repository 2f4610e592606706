// The frame the content hangs in when the transform is anchored to a spatial anchor
// (XR_FB_spatial_entity, _storage, _query): found again by its UUID, located every frame; and the
// anchor `--create-anchor` makes at the scan's origin and saves. Requests are asynchronous: their
// completion events go to handleEvent. Anything that stops it (no anchors, a malformed or unknown
// UUID, a failed save) is one line through `problem`, and the content stays in STAGE.
#pragma once

#include "openxr_util.h"

#include <functional>
#include <optional>
#include <string>

namespace mrc::xr {

class SessionLog;

class SpatialAnchor {
public:
    using Problem = std::function<void(const std::string&)>;
    SpatialAnchor(XrInstance instance, XrSession session, XrSpace stage, bool offered, SessionLog& log, Problem problem);

    void find(const std::string& uuid);        // starts the query
    void createAtOrigin(XrTime time);          // once; reports when the runtime has no anchors
    void handleEvent(const XrEventDataBuffer& event);
    std::optional<Eigen::Isometry3d> locate(XrTime time) const;  // the anchor's pose in STAGE, once found and tracked
    bool found() const { return space_ != XR_NULL_HANDLE; }
    const std::string& created() const { return created_; }     // the UUID saved by createAtOrigin

private:
    XrInstance instance_;
    XrSession session_;
    XrSpace stage_, space_ = XR_NULL_HANDLE;
    bool offered_;
    SessionLog& log_;
    Problem problem_;
    std::string uuid_, created_;
    XrUuidEXT wanted_{};  // the query's filter points here until it completes
    XrAsyncRequestIdFB query_ = 0, create_ = 0, save_ = 0;
    bool create_asked_ = false;
};

}  // namespace mrc::xr
