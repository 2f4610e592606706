// Spatial anchors (XR_FB_spatial_entity, _storage, _query): anchors made asynchronously with
// UUIDs, located every frame, saved to a JSON file (settings.anchor_store) so a later session
// finds them, and moved by the input script to mimic re-localisation drift between sessions.
// XR_EXT_future is not offered: the 1.0.20 headers predate it and the FB calls do not use it.
#pragma once

#include "objects.h"

#include <filesystem>
#include <map>
#include <string>

namespace mrc::xrsim {

// The saved anchors: UUID -> pose in STAGE. Every change is written at once, atomically.
class AnchorStore {
public:
    explicit AnchorStore(std::filesystem::path path) : path_(std::move(path)) {}
    std::map<std::string, Eigen::Isometry3d> load() const;  // throws std::runtime_error naming the file
    void put(const std::string& uuid, const Eigen::Isometry3d& pose_in_stage);
    bool erase(const std::string& uuid);
    // Moves saved anchors ("*" = all) by a translation and a turn about +y in place; returns how many.
    int move(const std::string& uuid, const Eigen::Vector3d& translation_m, double yaw_deg);
    const std::filesystem::path& path() const { return path_; }

private:
    void write(const std::map<std::string, Eigen::Isometry3d>& anchors) const;
    std::filesystem::path path_;
};

std::string uuidText(const XrUuidEXT& uuid);  // 8-4-4-4-12 lower-case hex
XrUuidEXT uuidFromText(const std::string& text);
XrUuidEXT newUuid();                          // random (version 4)

// Runs the instance's pending asynchronous requests (their completion events go on its queue).
void runPendingRequests(Instance& instance);
// The script's move_anchor: the store and this session's live anchors of that UUID move.
void moveAnchors(Session& session, const std::string& uuid, const Eigen::Vector3d& translation_m, double yaw_deg);

}  // namespace mrc::xrsim
