// What the headset shows: the reconstructions (each at its registered pose in the scan's frame,
// which the headset takes as STAGE) and the scan (the stand-in for the room on runtimes without
// passthrough). Loaded before the frame loop starts; a file that cannot be read is reported and
// left out, the others still shown.
#pragma once

#include "mrc/model/scene.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace mrc::xr {

struct ContentItem {
    std::string name, path;
    std::shared_ptr<const AssetData> data;  // shared: a worker registers it while the renderer shows it
    Eigen::Matrix4d model_to_stage = Eigen::Matrix4d::Identity();
};

struct Content {
    std::vector<ContentItem> reconstructions;
    std::vector<ContentItem> scan;     // zero or one
    std::vector<std::string> problems; // one line each, naming the file
    // The spatial anchor the transform is anchored to (the export's anchor of kind
    // "spatial_anchor"), 8-4-4-4-12 hex; empty: the scan's frame is STAGE.
    std::string anchor_uuid;
};

// transform_path: a registration result, anchored export, Unity JSON or 4x4 text (every file the
// studio's export writes), applied to every reconstruction; empty = they are in the scan's frame.
Content loadContent(const std::vector<std::string>& reconstructions, const std::string& transform_path, const std::string& scan);

// A studio project (docs/project-file.md): the scan is the target of the selected registration run
// (else of the last run); every other asset is a reconstruction, placed where the studio shows it,
// relative to the scan. Each asset is read as the studio read it (its import options and import
// transform). Throws std::runtime_error naming the file when it is no project.
Content loadProjectContent(const std::string& project_path);
// The file of a project's scan (as loadProjectContent picks it); empty when it has no registration.
std::string projectScanFile(const std::string& project_path);

}  // namespace mrc::xr
