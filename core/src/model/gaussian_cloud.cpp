#include "mrc/model/gaussian_cloud.h"

#include "mrc/util/compact.h"
#include "mrc/util/error.h"

#include <algorithm>

namespace mrc {

const char* toString(AxisConvention convention) {
    switch (convention) {
        case AxisConvention::RDF: return "RDF";
        case AxisConvention::RUB: return "RUB";
        case AxisConvention::Unity: return "Unity";
        case AxisConvention::Unknown: break;
    }
    return "unknown";
}

AxisConvention axisConventionFromString(const std::string& name) {
    if (name == "RDF" || name == "rdf") return AxisConvention::RDF;
    if (name == "RUB" || name == "rub") return AxisConvention::RUB;
    if (name == "Unity" || name == "unity") return AxisConvention::Unity;
    if (name == "unknown") return AxisConvention::Unknown;
    throw ParameterError("unknown axis convention '" + name + "' (expected RDF, RUB, Unity or unknown)");
}

int shDegreeForRestCount(int rest_per_channel) {
    for (int degree = 0; degree <= 3; ++degree)
        if (shRestCoefficientCount(degree) == rest_per_channel) return degree;
    return -1;
}

void GaussianCloud::resize(std::size_t n, int degree) {
    if (degree < 0 || degree > 3) throw ParameterError("SH degree must be 0..3, got " + std::to_string(degree));
    sh_degree = degree;
    means.resize(3 * n);
    log_scales.resize(3 * n);
    rotations.resize(4 * n);
    opacity_logits.resize(n);
    sh_dc.resize(3 * n);
    sh_rest.resize(n * 3 * static_cast<std::size_t>(shRestCoefficientCount(degree)));
}

float GaussianCloud::anisotropy(std::size_t i) const {
    const float a = log_scales[3 * i], b = log_scales[3 * i + 1], c = log_scales[3 * i + 2];
    // Ratios of exponentials computed in log space: exact and free of overflow for huge scales.
    if (surfels) return std::exp(std::min(a, b) - std::max(a, b));
    return std::exp(std::min({a, b, c}) - std::max({a, b, c}));
}

Eigen::Matrix3f GaussianCloud::covariance(std::size_t i) const {
    const Eigen::Matrix3f r = rotation(i).normalized().toRotationMatrix();
    const Eigen::Vector3f s = sigma(i);
    return r * s.cwiseProduct(s).asDiagonal() * r.transpose();
}

void GaussianCloud::setSplat(std::size_t i, const Eigen::Vector3d& mean, const Eigen::Quaterniond& rotation,
                             const Eigen::Vector3d& sigma, double alpha, const Eigen::Vector3d& colour) {
    const Eigen::Quaterniond q = rotation.normalized();
    for (int k = 0; k < 3; ++k) {
        means[3 * i + k] = static_cast<float>(mean[k]);
        log_scales[3 * i + k] = static_cast<float>(std::log(sigma[k]));
        sh_dc[3 * i + k] = static_cast<float>((colour[k] - 0.5) / kShC0);
    }
    rotations[4 * i] = static_cast<float>(q.w());
    rotations[4 * i + 1] = static_cast<float>(q.x());
    rotations[4 * i + 2] = static_cast<float>(q.y());
    rotations[4 * i + 3] = static_cast<float>(q.z());
    opacity_logits[i] = logit(static_cast<float>(std::clamp(alpha, 1e-4, 1.0 - 1e-4)));
}

void GaussianCloud::compact(std::span<const std::uint8_t> keep) {
    if (keep.size() != size()) throw Error("Gaussian cloud: keep mask does not match the splat count");
    compactRecords(means, 3, keep);
    compactRecords(log_scales, 3, keep);
    compactRecords(rotations, 4, keep);
    compactRecords(sh_dc, 3, keep);
    compactRecords(sh_rest, 3 * static_cast<std::size_t>(shRestPerChannel()), keep);
    compactRecords(opacity_logits, 1, keep);
}

void flipRdfRub(GaussianCloud& cloud) {
    // Sign of each real SH basis function (bands 1..3, m = -l..l) under (x, y, z) -> (x, -y, -z).
    constexpr float kShSign[15] = {-1, -1, 1, -1, 1, 1, -1, 1, -1, 1, -1, -1, 1, -1, 1};
    const std::size_t n = cloud.size();
    const std::size_t k_count = static_cast<std::size_t>(cloud.shRestPerChannel());
    for (std::size_t i = 0; i < n; ++i) {
        cloud.means[3 * i + 1] = -cloud.means[3 * i + 1];
        cloud.means[3 * i + 2] = -cloud.means[3 * i + 2];
        // R' = S R S with S = diag(1, -1, -1): the quaternion's y and z parts change sign.
        cloud.rotations[4 * i + 2] = -cloud.rotations[4 * i + 2];
        cloud.rotations[4 * i + 3] = -cloud.rotations[4 * i + 3];
        for (std::size_t k = 0; k < k_count; ++k)
            if (kShSign[k] < 0)
                for (std::size_t c = 0; c < 3; ++c) cloud.sh_rest[(i * k_count + k) * 3 + c] *= -1.0f;
    }
    if (cloud.convention == AxisConvention::RDF) cloud.convention = AxisConvention::RUB;
    else if (cloud.convention == AxisConvention::RUB) cloud.convention = AxisConvention::RDF;
}

void GaussianCloud::validate() const {
    const std::size_t n = size();
    auto check = [&](const FloatArray& array, std::size_t per, const char* what) {
        if (array.size() != per * n)
            throw Error(std::string("Gaussian cloud: ") + what + " has " + std::to_string(array.size()) +
                        " values, expected " + std::to_string(per * n));
    };
    if (sh_degree < 0 || sh_degree > 3) throw Error("Gaussian cloud: SH degree out of range");
    check(means, 3, "means");
    check(log_scales, 3, "log_scales");
    check(rotations, 4, "rotations");
    check(sh_dc, 3, "sh_dc");
    check(sh_rest, 3 * static_cast<std::size_t>(shRestPerChannel()), "sh_rest");
}

std::size_t GaussianCloud::memoryBytes() const {
    return sizeof(float) * (means.size() + log_scales.size() + rotations.size() + opacity_logits.size() +
                            sh_dc.size() + sh_rest.size());
}

}  // namespace mrc
