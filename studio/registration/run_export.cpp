#include "registration/run_export.h"

#include "mrc/io/load.h"
#include "mrc/model/apply_transform.h"
#include "mrc/registration/result_export.h"
#include "mrc/util/atomic_file.h"

#include <QFileInfo>

#include <nlohmann/json.hpp>

namespace mrc::studio {
namespace {

nlohmann::json facts(const StudioAsset& asset) {
    return registration::fileFacts(asset.path.toStdString(), asset.format.toStdString(), kindOf(*asset.data), asset.import_frame);
}

registration::AnchorFrame toCore(const RegistrationPanel::Anchor& a) {
    registration::AnchorFrame frame;
    frame.kind = a.kind.toStdString();
    frame.name = a.name.isEmpty() ? std::string("scan") : a.name.toStdString();
    frame.uuid = a.uuid.toStdString();
    frame.up_axis = a.up_axis.toStdString();
    return frame;
}

}  // namespace

nlohmann::json runDocument(const RegistrationRun& run, const StudioAsset& source, const StudioAsset& target,
                           const RegistrationPanel::Anchor& anchor) {
    nlohmann::json doc = registration::anchoredDocument(run.result, run.params, toCore(anchor), facts(source), facts(target));
    if (!run.residuals.distance_m.empty())
        doc["residuals"] = {{"mode", "nearest_point"},
                            {"within_1cm", run.residuals.within_1cm},
                            {"within_2cm", run.residuals.within_2cm},
                            {"within_5cm", run.residuals.within_5cm},
                            {"median_m", run.residuals.median_m},
                            {"mean_m", run.residuals.mean_m},
                            {"points", run.residuals.distance_m.size()}};
    return doc;
}

QStringList exportRun(const RegistrationRun& run, const StudioAsset& source, const StudioAsset& target,
                      const RegistrationPanel::Anchor& anchor, const QString& json_path, bool write_aligned_source) {
    const nlohmann::json doc = runDocument(run, source, target, anchor);
    const QFileInfo info(json_path);
    QString stem = info.completeBaseName();
    if (stem.endsWith(".registration")) stem.chop(13);
    const QString base = info.absolutePath() + "/" + stem;
    QStringList written;
    writeFileAtomically(json_path.toStdString(), [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
    written << json_path;
    const QString unity = base + ".unity.json";
    writeFileAtomically(unity.toStdString(), [&](std::ostream& out) { out << doc.at("unity").dump(2) << "\n"; });
    written << unity;
    const QString matrix = base + ".matrix.txt";
    writeFileAtomically(matrix.toStdString(), [&](std::ostream& out) {
        out << registration::matrixText(run.result.transform, "maps " + QFileInfo(source.path).fileName().toStdString() + " into the frame of " +
                                                                  QFileInfo(target.path).fileName().toStdString() + " (metres, row-major)");
    });
    written << matrix;
    if (write_aligned_source) {
        const QString aligned = base + ".aligned.ply";
        AssetData moved = *source.data;
        applyTransform(moved, run.result.transform);
        io::save(aligned.toStdString(), moved);  // the PLY writers write through a temporary file too
        written << aligned;
    }
    return written;
}

}  // namespace mrc::studio
