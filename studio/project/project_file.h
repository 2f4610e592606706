// The studio's project (.mrcproj, JSON, schema mrcompare.project/1): the assets with their import
// options, placements, looks and filters, the registration runs, the camera and the export anchor.
// Asset paths are stored relative to the project's folder where they lie below it, and absolute
// too, so a project moved with its data still opens. Written atomically: never half a project.
#pragma once

#include "registration/registration_panel.h"
#include "registration/registration_run.h"
#include "scene/studio_asset.h"

#include <QString>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace mrc::studio {

struct ProjectState {
    struct Asset {
        QString path;  // absolute
        plugin::ParameterValues import_options;
        AssetAppearance appearance;
        Transform placement;
        // How the file came into the world when saved (identity in projects from before the
        // world frame): placements and runs are converted when it reads in differently now.
        Transform import_transform;
        std::optional<FilterSettings> filters;
        bool visible = true;
    };
    struct Camera {
        std::array<double, 3> position{}, focal_point{}, view_up{0, 1, 0};
        double view_angle_deg = 30.0;
    };
    std::vector<Asset> assets;
    std::vector<std::shared_ptr<RegistrationRun>> runs;  // without per-point residuals (recomputed on demand)
    std::optional<Camera> camera;
    bool side_by_side = false;
    RegistrationPanel::Anchor anchor;
    int selected_run = -1;
    // Manual alignment's point pairs, each point in its asset's own frame (nullopt: not picked yet).
    std::vector<std::pair<std::optional<Eigen::Vector3d>, std::optional<Eigen::Vector3d>>> point_pairs;
};

// Throws mrc::Error (FileError naming the file) when it cannot be written or read, or is no project.
void writeProject(const QString& path, const ProjectState& state);
ProjectState readProject(const QString& path);

}  // namespace mrc::studio
