#include "registration/run_export.h"

#include "mrc/document/export_files.h"

#include <QFileInfo>

#include <nlohmann/json.hpp>

namespace mrc::studio {
namespace {

nlohmann::json facts(const StudioAsset& asset) {
    return document::fileFacts(asset.path.toStdString(), asset.format.toStdString(), kindOf(*asset.data), asset.import_frame);
}

document::AnchorFrame toCore(const RegistrationPanel::Anchor& a) {
    document::AnchorFrame frame;
    frame.kind = a.kind.toStdString();
    frame.name = a.name.isEmpty() ? std::string("scan") : a.name.toStdString();
    frame.uuid = a.uuid.toStdString();
    frame.up_axis = a.up_axis.toStdString();
    return frame;
}

}  // namespace

nlohmann::json runDocument(const RegistrationRun& run, const StudioAsset& source, const StudioAsset& target,
                           const RegistrationPanel::Anchor& anchor) {
    nlohmann::json doc = document::anchoredDocument(run.result, run.params, toCore(anchor), facts(source), facts(target));
    if (!run.residuals.distance_m.empty()) doc["residuals"] = document::residualSummary(run.residuals);
    return doc;
}

QStringList exportRun(const RegistrationRun& run, const StudioAsset& source, const StudioAsset& target,
                      const RegistrationPanel::Anchor& anchor, const QString& json_path, bool write_aligned_source) {
    document::ExportChoice choice;
    if (write_aligned_source) choice.aligned_source = source.data.get();
    QStringList written;
    for (const std::string& file : document::writeExport(runDocument(run, source, target, anchor), json_path.toStdString(), choice))
        written << QString::fromStdString(file);
    return written;
}

}  // namespace mrc::studio
