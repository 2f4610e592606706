// The kinds of component core is extended with, built in or loaded from plugins: file importers and
// exporters, coarse and fine registration estimators, image metrics. Each has a unique name, a
// one-line description and typed parameters (modelled on CloudCompare's plugin interfaces).
#pragma once

#include "mrc/io/read_report.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/scene.h"
#include "mrc/model/triangle_mesh.h"
#include "mrc/plugin/parameters.h"
#include "mrc/registration/estimates.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrc::plugin {

class Component {
public:
    virtual ~Component() = default;
    virtual std::string name() const = 0;         // unique within its kind, e.g. "ply"
    virtual std::string description() const = 0;  // one line for --help and the studio
    virtual std::vector<ParameterSpec> parameters() const { return {}; }
};

struct ImportResult {
    AssetData data;
    io::ReadReport report;
    LengthUnit units = LengthUnit::Metres;
    std::string up_axis;  // "+y", "-z", ... when the format or file states it; "" when unknown
    bool up_axis_by_format = false;  // up_axis is the format's convention, not the file's own statement
};

class Importer : public Component {
public:
    // File-name endings it reads, lower case without the dot ("ply", "spz").
    virtual std::vector<std::string> extensions() const = 0;
    // How sure the importer is that it reads this file, from its first bytes (up to 4 KiB) and its
    // name: 0 = not at all, 50 = by extension only, 100 = by content. Must not throw.
    virtual int probe(std::span<const std::uint8_t> head, const std::string& path) const = 0;
    // Reads the file; throws FileError naming the file and place on bad input.
    virtual ImportResult read(const std::string& path, const ParameterValues& options) const = 0;
};

class Exporter : public Component {
public:
    virtual std::vector<std::string> extensions() const = 0;
    virtual bool accepts(AssetKind kind) const = 0;
    // Writes atomically; throws FileError / ParameterError.
    virtual void write(const std::string& path, const AssetData& data, const ParameterValues& options) const = 0;
};

class CoarseEstimator : public Component {
public:
    // Deterministic for a given seed (a parameter where the method is randomised).
    virtual CoarseEstimate estimate(const Correspondences& correspondences, const ParameterValues& options) const = 0;
};

class FineEstimator : public Component {
public:
    virtual FineEstimate refine(const PointCloud& source, const PointCloud& target, const Transform& initial,
                                const ParameterValues& options) const = 0;
};

class ImageMetric : public Component {
public:
    virtual bool higherIsBetter() const = 0;
    virtual std::string unit() const = 0;  // "dB", "" ...
    // Images must have the same size and channel count; throws ParameterError otherwise.
    virtual double compute(const Image& a, const Image& b, const ParameterValues& options) const = 0;
};

}  // namespace mrc::plugin
