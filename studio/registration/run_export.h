// Writing a run out: the anchored result document (mrcompare.registration/1), the same transform
// for Unity and as a plain 4x4, and optionally the source moved into the scan's frame. Every file
// is written atomically (write, then rename).
#pragma once

#include "registration/registration_panel.h"
#include "registration/registration_run.h"
#include "scene/studio_asset.h"

#include <nlohmann/json_fwd.hpp>

#include <QStringList>

namespace mrc::studio {

// The complete document of a run, with the input files' facts (content hashes) and the residuals.
nlohmann::json runDocument(const RegistrationRun& run, const StudioAsset& source, const StudioAsset& target,
                           const RegistrationPanel::Anchor& anchor);

// Writes `json_path` and beside it NAME.unity.json, NAME.matrix.txt and, when asked,
// NAME.aligned.ply; returns the paths written. Throws mrc::Error (e.g. a malformed anchor UUID,
// a folder that cannot be written).
QStringList exportRun(const RegistrationRun& run, const StudioAsset& source, const StudioAsset& target,
                      const RegistrationPanel::Anchor& anchor, const QString& json_path, bool write_aligned_source);

}  // namespace mrc::studio
