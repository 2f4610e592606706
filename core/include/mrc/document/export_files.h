// The files an export writes side by side, the same from the studio's Export and the CLI
// (mrcompare register --anchor, mrcompare export): NAME.registration.json (the anchored document),
// NAME.unity.json (its Unity transform), NAME.matrix.txt (the 4x4 matrix) and, when asked,
// NAME.aligned.ply (the source moved into the target's frame). Each is written atomically.
#pragma once

#include "mrc/document/registration_document.h"
#include "mrc/model/scene.h"
#include "mrc/registration/residuals.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mrc::document {

// The residual map an export summarises: every source element's distance to the nearest target
// point at the result's pose, clamped at 0.5 m (what the studio shows after a run).
registration::ResidualParams exportResidualParams();
// The document's `residuals` object (shares within 1, 2 and 5 cm, median, mean, count).
nlohmann::json residualSummary(const registration::Residuals& residuals);

struct ExportChoice {
    bool unity = true;   // NAME.unity.json
    bool matrix = true;  // NAME.matrix.txt
    const AssetData* aligned_source = nullptr;  // NAME.aligned.ply of this (in the source's frame) when given
};

// Writes `document` to json_path and the side files beside it (NAME is json_path's name without
// ".json" and ".registration"); returns the paths written. Throws FileError naming the file.
std::vector<std::string> writeExport(const nlohmann::json& document, const std::string& json_path, const ExportChoice& choice = {});

}  // namespace mrc::document
