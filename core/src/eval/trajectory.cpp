#include "mrc/eval/trajectory.h"

#include "mrc/registration/umeyama.h"
#include "mrc/util/error.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace mrc::eval {

Trajectory readTumTrajectory(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw FileError(path, "cannot open");
    Trajectory trajectory;
    std::string line;
    std::uint64_t number = 0;
    while (std::getline(in, line)) {
        ++number;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream values(line);
        double v[8];
        for (double& x : v)
            if (!(values >> x) || !std::isfinite(x))
                throw FileError(path, "a TUM pose line needs 8 finite numbers: t tx ty tz qx qy qz qw", FileLocation::atLine(number));
        try {
            trajectory.push_back({v[0], Transform::fromQuaternionTranslation(Eigen::Quaterniond(v[7], v[4], v[5], v[6]),
                                                                             Eigen::Vector3d(v[1], v[2], v[3]))});
        } catch (const ParameterError& e) {
            throw FileError(path, e.what(), FileLocation::atLine(number));
        }
    }
    return trajectory;
}

std::vector<std::pair<std::size_t, std::size_t>> associate(const Trajectory& reference, const Trajectory& estimate,
                                                           double max_difference_s) {
    const bool estimate_shorter = estimate.size() <= reference.size();
    const Trajectory& shorter = estimate_shorter ? estimate : reference;
    const Trajectory& longer = estimate_shorter ? reference : estimate;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < shorter.size(); ++i) {
        std::size_t best = 0;
        double best_difference = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < longer.size(); ++j) {
            const double d = std::abs(longer[j].time_s - shorter[i].time_s);
            if (d < best_difference) best_difference = d, best = j;
        }
        if (best_difference <= max_difference_s)
            pairs.emplace_back(estimate_shorter ? best : i, estimate_shorter ? i : best);
    }
    return pairs;
}

TrajectoryAlignment alignTrajectories(const Trajectory& reference, const Trajectory& estimate, bool with_scale,
                                      double max_difference_s) {
    const auto pairs = associate(reference, estimate, max_difference_s);
    if (pairs.size() < 3)
        throw ParameterError("trajectory alignment needs at least 3 poses associated within " +
                             std::to_string(max_difference_s) + " s; found " + std::to_string(pairs.size()));
    Eigen::Matrix3Xd from(3, static_cast<Eigen::Index>(pairs.size())), to(3, static_cast<Eigen::Index>(pairs.size()));
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        to.col(static_cast<Eigen::Index>(k)) = reference[pairs[k].first].pose.translation();
        from.col(static_cast<Eigen::Index>(k)) = estimate[pairs[k].second].pose.translation();
    }
    TrajectoryAlignment result;
    result.pairs = pairs.size();
    result.estimate_to_reference = registration::umeyama(from, to, {}, with_scale);
    double squared = 0.0;
    for (Eigen::Index k = 0; k < from.cols(); ++k) {
        const double d = (result.estimate_to_reference.apply(from.col(k)) - to.col(k)).norm();
        squared += d * d;
        result.ape_max_m = std::max(result.ape_max_m, d);
    }
    result.ape_rmse_m = std::sqrt(squared / static_cast<double>(from.cols()));
    return result;
}

PoseError poseError(const Pose& estimate, const Pose& truth) {
    return {(estimate.translation() - truth.translation()).norm(), estimate.rotationErrorDegrees(truth)};
}

}  // namespace mrc::eval
