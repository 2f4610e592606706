#include "mrc/io/world_import.h"

#include "mrc/model/apply_transform.h"
#include "mrc/util/error.h"
#include "mrc/util/translatable.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mrc::io {

bool upAxisFromShape(const FloatArray& xyz, double metres_per_unit, UpAxis& up, Message& reason) {
    const std::size_t n = xyz.size() / 3;
    if (n < 8) return false;
    // Robust extents on at most 50 000 points: stray points (a splat floater, a LiDAR hit far out)
    // must not decide which way is up.
    const std::size_t stride = std::max<std::size_t>(1, n / 50000);
    std::array<double, 3> extent{};
    for (int k = 0; k < 3; ++k) {
        std::vector<float> values;
        values.reserve(n / stride + 1);
        for (std::size_t i = 0; i < n; i += stride)
            if (std::isfinite(xyz[3 * i + k])) values.push_back(xyz[3 * i + k]);
        if (values.size() < 8) return false;
        const auto at = [&](double q) {
            auto it = values.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
            std::nth_element(values.begin(), it, values.end());
            return static_cast<double>(*it);
        };
        const double lo = at(0.02), hi = at(0.98);
        extent[k] = (hi - lo) * metres_per_unit;
    }
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return extent[a] < extent[b]; });
    // A room or a site: 3 m or more across, and its height plainly its smallest side.
    if (extent[order[2]] < 3.0 || !(extent[order[0]] < 0.5 * extent[order[1]])) return false;
    up = order[0] == 0 ? UpAxis::PosX : order[0] == 1 ? UpAxis::PosY : UpAxis::PosZ;
    reason = sentence("UpAxis", "guessed from the shape: %1 m along %2 against %3 m and %4 m (a room lies flat); %5 keeps the file's axes")
                 .with(number(extent[order[0]], 1), std::string(1, "xyz"[order[0]]), number(extent[order[1]], 1),
                       number(extent[order[2]], 1), sentence("Setting", "up=+y"));
    return true;
}

bool upAxisFromViewDirection(const FloatArray& normals, UpAxis& up, Message& reason) {
    const std::size_t n = normals.size() / 3;
    if (n < 100) return false;
    const std::size_t stride = std::max<std::size_t>(1, n / 50000);
    std::size_t counted = 0, toward = 0, away = 0;
    constexpr float kCos20 = 0.9397f;  // within 20 degrees of the axis
    for (std::size_t i = 0; i < n; i += stride) {
        const float x = normals[3 * i], y = normals[3 * i + 1], z = normals[3 * i + 2];
        const float length = std::sqrt(x * x + y * y + z * z);
        if (!(length > 0.5f && length < 2.0f)) continue;  // NaN or no normal
        ++counted;
        toward += z < -kCos20 * length;
        away += z > kCos20 * length;
    }
    if (counted < 100 || toward < 0.6 * static_cast<double>(counted) || away > 0.01 * static_cast<double>(counted)) return false;
    up = UpAxis::NegY;
    reason = sentence("UpAxis",
                      "guessed from the normals: %1 % face a viewer looking along +z, as in a depth camera's frame (x right, y down, "
                      "z forward); %2 keeps the file's axes")
                 .with(percent(static_cast<double>(toward) / static_cast<double>(counted)), sentence("Setting", "up=+y"));
    return true;
}

ImportFrame importFrameOf(const LoadResult& loaded) {
    return {loaded.units, loaded.world_up.empty() ? std::string("+y") : loaded.world_up, loaded.world_up_reason, loaded.import_transform};
}

UpDecision decideUpAxis(const LoadResult& loaded, const std::string& choice) {
    UpDecision d;
    if (!choice.empty() && choice != "auto") {
        d.up = upAxisFromString(choice);
        d.reason = sentence("UpAxis", "as chosen (up=%1)").with(toString(d.up));
        return d;
    }
    if (!loaded.up_axis.empty() && !loaded.up_axis_by_format) {
        d.up = upAxisFromString(loaded.up_axis);
        d.reason = sentence("UpAxis", "the file states %1").with(toString(d.up));
        return d;
    }
    if (const auto* splats = std::get_if<GaussianCloud>(&loaded.data)) {
        switch (splats->convention) {
            case AxisConvention::RDF:
                d.up = UpAxis::NegY;
                d.reason = sentence("UpAxis", "3DGS in COLMAP's camera axes (RDF): y points down");
                break;
            case AxisConvention::RUB:
            case AxisConvention::Unity:
                d.reason = sentence("UpAxis", "the format's axes (%1): y points up").with(toString(splats->convention));
                break;
            case AxisConvention::Unknown: d.reason = sentence("UpAxis", "no statement: +y, as the world"); break;
        }
        return d;
    }
    if (upAxisFromShape(positionsOf(loaded.data), metresPerUnit(loaded.units), d.up, d.reason)) {
        if (!loaded.up_axis.empty() && upAxisFromString(loaded.up_axis) != d.up)
            d.reason = sentence("UpAxis", "%1 (the format's convention says %2)").with(d.reason, toString(upAxisFromString(loaded.up_axis)));
        d.guessed = true;
        return d;
    }
    if (const auto* cloud = std::get_if<PointCloud>(&loaded.data); cloud && loaded.up_axis.empty() && cloud->hasNormals() &&
                                                                     upAxisFromViewDirection(cloud->normals, d.up, d.reason)) {
        d.guessed = true;
        return d;
    }
    if (!loaded.up_axis.empty()) {
        d.up = upAxisFromString(loaded.up_axis);
        d.reason = sentence("UpAxis", "the format's convention: %1").with(toString(d.up));
        return d;
    }
    d.reason = sentence("UpAxis", "no statement: +y, as the world");
    return d;
}

LoadResult loadIntoWorld(const std::string& path, const LoadOptions& options, const plugin::Registry& registry) {
    LoadOptions own = options;
    std::string choice = options.up;
    // The studio keeps the choice with the importer's options: take it out before they are checked.
    if (own.options.has("up")) {
        const auto& value = own.options.all().at("up");
        if (const auto* text = std::get_if<std::string>(&value)) choice = *text;
        plugin::ParameterValues rest;
        for (const auto& [name, v] : own.options.all())
            if (name != "up") rest.set(name, v);
        own.options = rest;
    }
    if (!choice.empty() && choice != "auto") upAxisFromString(choice);  // a wrong axis fails before the file is read
    LoadResult loaded = load(path, own, registry);
    const UpDecision up = decideUpAxis(loaded, choice);
    loaded.import_transform = importTransform(loaded.units, up.up);
    loaded.world_up = toString(up.up);
    loaded.world_up_reason = up.reason;
    if (up.guessed) loaded.report.warn(sentence("ReadWarning", "%1: up axis %2, %3").with(path, toString(up.up), up.reason));
    if (!loaded.import_transform.isApprox(Transform{}, 0.0)) applyTransform(loaded.data, loaded.import_transform);
    // The world's axes are OpenGL's: what a writer states for splats (PLY's "Vertical axis: y", SPZ's RUB).
    if (auto* splats = std::get_if<GaussianCloud>(&loaded.data)) splats->convention = AxisConvention::RUB;
    return loaded;
}

plugin::ParameterSpec upAxisParameterSpec() {
    return {"up", plugin::ParameterType::Choice,
            translatable("PipelineParameters", "The file's axis that points up: auto (what the file or its format states, else a "
                                               "guess from a room's shape, else +y), or +x, -x, +y, -y, +z, -z"),
            "", std::string("auto"), {}, {}, {"auto", "+y", "-y", "+z", "-z", "+x", "-x"}};
}

LoadOptions loadOptionsFromText(const std::string& path, const std::vector<std::string>& pairs, const std::string& format,
                                const plugin::Registry& registry) {
    LoadOptions options;
    options.format = format;
    if (pairs.empty()) return options;
    std::shared_ptr<const plugin::Importer> importer;
    if (format.empty()) importer = detectImporter(path, registry);
    else importer = registry.importer(format);
    if (!importer) throw ParameterError("no importer named '" + format + "'");
    auto specs = importer->parameters();
    specs.push_back(upAxisParameterSpec());
    const plugin::ParameterValues all = plugin::parseParameterPairs(pairs, specs, "importer '" + importer->name() + "'");
    for (const auto& [name, value] : all.all()) {
        if (name == "up") options.up = std::get<std::string>(value);
        else options.options.set(name, value);
    }
    return options;
}

}  // namespace mrc::io
