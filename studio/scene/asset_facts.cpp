#include "scene/asset_facts.h"

#include "app/engine_text.h"

#include <QLocale>
#include <QStringList>

#include <algorithm>
#include <utility>
#include <vector>

namespace mrc::studio {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

QString AssetFacts::text(const inspect::AssetInfo& info) {
    const QLocale locale;
    auto number = [&](double v, int decimals) { return locale.toString(v, 'f', decimals); };
    auto unitName = [](LengthUnit unit) {
        switch (unit) {
            case LengthUnit::Metres:
                return tr("metres");
            case LengthUnit::Centimetres:
                return tr("centimetres");
            case LengthUnit::Millimetres:
                return tr("millimetres");
            case LengthUnit::Inches:
                return tr("inches");
            case LengthUnit::Feet:
                return tr("feet");
        }
        return QString();
    };
    const bool splats = info.kind == AssetKind::GaussianCloud, mesh = info.kind == AssetKind::Mesh;
    const bool in_world = !info.world_up.empty();

    std::vector<std::pair<QString, QString>> rows;
    rows.emplace_back(tr("format"), (splats ? tr("3D Gaussian splats")
                                     : mesh ? tr("triangle mesh")
                                            : tr("point cloud")) +
                                        ", " + tr("read by the '%1' importer").arg(q(info.format)));
    rows.emplace_back(tr("file size"),
                      tr("%1; in memory %2")
                          .arg(locale.formattedDataSize(static_cast<qint64>(info.file_bytes)),
                               locale.formattedDataSize(static_cast<qint64>(info.memory_bytes))));
    rows.emplace_back(splats ? tr("splats")
                      : mesh ? tr("vertices")
                             : tr("points"),
                      locale.toString(static_cast<qulonglong>(info.count)));
    if (mesh)
        rows.emplace_back(tr("faces"), tr("%1; %n texture(s)", nullptr, static_cast<int>(info.textures))
                                           .arg(locale.toString(static_cast<qulonglong>(info.faces))));
    QString units = unitName(info.units);
    if (info.units != LengthUnit::Metres && in_world) units += tr(", scaled to metres");
    if (!info.up_axis.empty()) units += tr("; the file's up axis %1").arg(q(info.up_axis));
    rows.emplace_back(tr("units"), units);
    if (in_world)
        rows.emplace_back(
            tr("up"),
            (info.world_up == "+y" ? tr("+y, as in the file")
                                   : tr("the file's %1, turned to the world's +y").arg(q(info.world_up))) +
                " (" + engineText(info.world_up_reason) + ")");
    if (info.bounds.valid) {
        auto vec = [&](const Eigen::Vector3d& v) {
            return QStringLiteral("[%1; %2; %3]").arg(number(v.x(), 4), number(v.y(), 4), number(v.z(), 4));
        };
        const Eigen::Vector3d size = info.bounds.max - info.bounds.min;
        rows.emplace_back(in_world ? tr("bounds (m)") : tr("bounds"),
                          vec(info.bounds.min) + " .. " + vec(info.bounds.max));
        rows.emplace_back(in_world ? tr("size (m)") : tr("size"),
                          QStringLiteral("%1 \u00d7 %2 \u00d7 %3")
                              .arg(number(size.x(), 4), number(size.y(), 4), number(size.z(), 4)));
    }
    if (info.kind == AssetKind::PointCloud) {
        rows.emplace_back(tr("normals"), info.has_normals ? tr("yes") : tr("no"));
        rows.emplace_back(tr("colours"), info.has_colors ? tr("yes") : tr("no"));
        if (!info.scalar_fields.empty()) {
            QStringList fields;
            for (const auto& f : info.scalar_fields) fields << q(f);
            rows.emplace_back(tr("scalar fields"), fields.join(", "));
        }
    }
    if (info.sh_degree) {
        rows.emplace_back(tr("SH degree"), locale.toString(*info.sh_degree));
        QString axes = q(info.convention);
        if (info.surfels) axes += "; " + tr("2D Gaussians (surfels)");
        if (info.antialiased) axes += "; " + tr("antialiased");
        rows.emplace_back(tr("axes"), axes);
    }
    if (info.mean_opacity) rows.emplace_back(tr("mean opacity"), number(*info.mean_opacity, 4));
    if (info.anisotropy) {
        const auto& a = *info.anisotropy;
        rows.emplace_back(tr("anisotropy ρ"),
                          tr("min %1  median %2  max %3")
                              .arg(locale.toString(a.min, 'e', 3), locale.toString(a.median, 'e', 3),
                                   locale.toString(a.max, 'e', 3)));
    }

    // Labels padded to the longest in this language: the panel's font is fixed-width.
    int width = 0;
    for (const auto& [label, value] : rows) width = std::max(width, static_cast<int>(label.size()));
    QString out = q(info.path) + "\n";
    for (const auto& [label, value] : rows) out += "  " + label.leftJustified(width + 2) + value + "\n";
    if (info.anisotropy) {
        const auto& a = *info.anisotropy;
        out += "  " +
               tr("log10 ρ histogram (half decades from %1 to %2)")
                   .arg(number(a.histogram_log10_low, 1), number(a.histogram_log10_high, 1)) +
               "\n";
        const std::size_t peak =
            std::max<std::size_t>(1, *std::max_element(a.histogram.begin(), a.histogram.end()));
        const double bin =
            (a.histogram_log10_high - a.histogram_log10_low) / static_cast<double>(a.histogram.size());
        std::size_t first = 0, last = a.histogram.size();
        while (first < last && a.histogram[first] == 0) ++first;  // the fixed grid's empty ends say nothing
        while (last > first && a.histogram[last - 1] == 0) --last;
        for (std::size_t b = first; b < last; ++b) {
            const double lo = a.histogram_log10_low + bin * static_cast<double>(b);
            out += QStringLiteral("    [%1, %2) %3 %4\n")
                       .arg(number(lo, 1), 5)
                       .arg(number(lo + bin, 1), 5)
                       .arg(locale.toString(static_cast<qulonglong>(a.histogram[b])), 10)
                       .arg(QString(static_cast<int>(a.histogram[b] * 40 / peak), QChar('#')));
        }
    }
    for (const auto& warning : info.warnings) out += "  " + tr("warning: %1").arg(engineText(warning)) + "\n";
    return out;
}

}  // namespace mrc::studio
