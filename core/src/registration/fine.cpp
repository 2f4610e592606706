#include "mrc/registration/fine.h"

#include "mrc/ann/kdtree.h"
#include "mrc/ann/radius_grid.h"
#include "mrc/util/error.h"
#include "mrc/util/voxel_grid.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <tbb/blocked_range.h>
#include <algorithm>
#include <cstring>
#include <array>
#include <chrono>
#include <memory>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

namespace mrc::registration {

const char* toString(FineMethod method) {
    switch (method) {
        case FineMethod::IcpPointToPoint: return "icp";
        case FineMethod::IcpPointToPlane: return "icp-plane";
        case FineMethod::Gicp: return "gicp";
        case FineMethod::Vgicp: return "vgicp";
    }
    return "?";
}

FineMethod fineMethodFromString(const std::string& name) {
    for (FineMethod m : {FineMethod::IcpPointToPoint, FineMethod::IcpPointToPlane, FineMethod::Gicp, FineMethod::Vgicp})
        if (name == toString(m)) return m;
    throw ParameterError("unknown fine method '" + name + "' (icp, icp-plane, gicp, vgicp)");
}

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Covariance of each point's k nearest neighbours, regularised to a plane (eigenvalues 1, 1, 1e-3
// times the point spacing squared) as GICP does: flat in the surface, thin across it.
// The neighbours come from a radius grid (27 cells) rather than the k-d tree: the radius is 1.5 x
// the median k-th neighbour distance of a sample, so most points find their k within it and keep
// the k nearest of them; those that do not (sparse borders, thick splat layers) try a coarser grid,
// then the k-d tree. On the synthetic room's fine clouds (65 k / 55 k points) the k-d tree's
// queries were most of VGICP's time.
std::vector<Eigen::Matrix3d> pointCovariances(const PointCloud& cloud, int k) {
    const std::size_t n = cloud.size();
    // The grids' radius from a k-d tree over a quarter of the points: there, the (k/4)-th nearest
    // lies about as far as the k-th in the whole cloud (the expected count in a ball scales with
    // the density, whatever the dimension). A tree over every point, as before, cost 2.6 ms of the
    // 25 ms of covariances on the pipeline's 16 k-point fine clouds; one is now built only for
    // the points that neither grid serves.
    std::vector<float> kth;
    {
        constexpr std::size_t kThinning = 4;
        const int k_thinned = std::max(2, static_cast<int>(k / kThinning));
        std::vector<std::uint32_t> subset;
        subset.reserve(n / kThinning + 1);
        for (std::size_t i = 0; i < n; i += kThinning) subset.push_back(static_cast<std::uint32_t>(i));
        const ann::KdTree3 thinned(cloud.positions, subset);
        std::vector<int> nn;
        std::vector<float> d2;
        const std::size_t step = std::max<std::size_t>(1, subset.size() / 512);
        for (std::size_t s = 0; s < subset.size(); s += step) {
            thinned.knn(&cloud.positions[3 * std::size_t(subset[s])], k_thinned, nn, d2);
            if (static_cast<int>(d2.size()) == k_thinned) kth.push_back(d2.back());
        }
    }
    float radius = 0.0f;
    if (!kth.empty()) {
        std::nth_element(kth.begin(), kth.begin() + static_cast<std::ptrdiff_t>(kth.size() / 2), kth.end());
        radius = 1.5f * std::sqrt(kth[kth.size() / 2]);
    }
    // A second grid, 1.3 x coarser, catches almost all of the rest: on noisy splat centres a
    // quarter of the points had fewer than k within the first radius (15 621 of 65 k; 46 left after
    // the second grid), and their k-d tree queries were half of the covariances' time (65 k
    // points: 0.14 → 0.10 s; 1.6x, 2x and 2.5x were slower).
    std::vector<ann::RadiusGrid> grids;
    if (radius > 0.0f && std::isfinite(radius)) {
        grids.emplace_back(cloud.positions, radius);
        grids.emplace_back(cloud.positions, 1.3f * radius);
    }
    std::vector<Eigen::Matrix3d> covariances(n);
    // The scatter of the neighbours, regularised: with the eigenvalues replaced by (ε, 1, 1) the
    // covariance is I - (1 - ε) n nᵀ for the normal n (the smallest eigenvalue's eigenvector),
    // which needs no product of the eigenvector matrices.
    auto regularised = [](const Eigen::Vector3d& sum, const Eigen::Matrix3d& sum_of_squares, double count) -> Eigen::Matrix3d {
        const Eigen::Vector3d mean = sum / count;
        // The closed-form 3x3 solver: a few times faster than the iterative one.
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
        eigen.computeDirect(sum_of_squares / count - mean * mean.transpose());
        const Eigen::Vector3d normal = eigen.eigenvectors().col(0);  // eigenvalues ascend
        return Eigen::Matrix3d::Identity() - (1.0 - 1e-3) * normal * normal.transpose();
    };
    auto covarianceOf = [&](const std::vector<int>& nn) -> Eigen::Matrix3d {
        if (nn.size() < 3) return Eigen::Matrix3d::Identity() * 1e-4;
        // About the first neighbour, so the sums of squares do not cancel far from the origin.
        const Eigen::Vector3d origin = cloud.position(static_cast<std::size_t>(nn[0])).cast<double>();
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Matrix3d squares = Eigen::Matrix3d::Zero();
        for (int j : nn) {
            const Eigen::Vector3d d = cloud.position(static_cast<std::size_t>(j)).cast<double>() - origin;
            sum += d;
            squares += d * d.transpose();
        }
        return regularised(sum, squares, static_cast<double>(nn.size()));
    };
    // Cell by cell over each grid in turn, for the points still without k neighbours: a cell's
    // candidates are gathered once and their distances computed in one vectorised loop per point
    // (the 0.05 m room clouds: 0.16 → 0.14 s for the first grid alone). The rest: the k-d tree.
    // Those within the radius are kept without branches as one 64-bit key each (the distance's
    // bits, which order like the distance for non-negative floats, above the candidate's slot), so
    // the k nearest are one nth_element over integers. (Pairs pushed back one by one, then
    // nth_element over pairs, were a third of the covariances' time.)
    std::vector<std::uint8_t> pending(n, 1);
    for (std::size_t g = 0; g < grids.size(); ++g) {
        const ann::RadiusGrid& grid = grids[g];
        const float radius2 = grid.radiusSquared();
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grid.cellCount(), 16), [&](const auto& range) {
            ann::RadiusGrid::Candidates candidates;
            std::vector<float> d2;
            std::vector<std::uint64_t> keys;
            for (std::size_t c = range.begin(); c < range.end(); ++c) {
                const auto points = grid.cellPoints(c);
                if (std::none_of(points.begin(), points.end(), [&](std::uint32_t i) { return pending[i] != 0; })) continue;
                grid.gatherCandidates(c, candidates);
                const std::size_t m = candidates.index.size();
                d2.resize(m);
                keys.resize(m);
                for (const std::uint32_t i : points) {
                    if (!pending[i]) continue;
                    const float qx = cloud.positions[3 * std::size_t(i)], qy = cloud.positions[3 * std::size_t(i) + 1],
                                qz = cloud.positions[3 * std::size_t(i) + 2];
                    for (std::size_t t = 0; t < m; ++t) {
                        const float ex = candidates.x[t] - qx, ey = candidates.y[t] - qy, ez = candidates.z[t] - qz;
                        d2[t] = ex * ex + ey * ey + ez * ez;
                    }
                    std::size_t found = 0;
                    for (std::size_t t = 0; t < m; ++t) {
                        std::uint32_t bits;
                        std::memcpy(&bits, &d2[t], 4);
                        keys[found] = (std::uint64_t(bits) << 32) | t;
                        found += d2[t] <= radius2;
                    }
                    if (found < static_cast<std::size_t>(k)) continue;
                    std::nth_element(keys.begin(), keys.begin() + (k - 1), keys.begin() + static_cast<std::ptrdiff_t>(found));
                    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                    Eigen::Matrix3d squares = Eigen::Matrix3d::Zero();
                    for (int q = 0; q < k; ++q) {
                        const std::size_t t = static_cast<std::uint32_t>(keys[static_cast<std::size_t>(q)]);
                        // About the query point, so the sums of squares do not cancel far from the origin.
                        const Eigen::Vector3d d(candidates.x[t] - qx, candidates.y[t] - qy, candidates.z[t] - qz);
                        sum += d;
                        squares += d * d.transpose();
                    }
                    covariances[i] = regularised(sum, squares, static_cast<double>(k));
                    pending[i] = 0;
                }
            }
        });
    }
    if (std::none_of(pending.begin(), pending.end(), [](std::uint8_t p) { return p != 0; })) return covariances;
    const ann::KdTree3 tree(cloud.positions);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const auto& range) {
        std::vector<int> nn;
        std::vector<float> d2;
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            if (!pending[i]) continue;
            tree.knn(&cloud.positions[3 * i], k, nn, d2);
            covariances[i] = covarianceOf(nn);
        }
    });
    return covariances;
}

struct Voxel {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    double count = 0;
    Eigen::Vector3i cell = Eigen::Vector3i::Zero();
};

// The voxel and its six face neighbours (VGICP's DIRECT7 search).
const Eigen::Vector3i kDirect7[7] = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
}

Transform exponential(const Vector6& xi, const Transform& pose) {
    const Eigen::Vector3d omega = xi.head<3>();
    const double angle = omega.norm();
    const Eigen::Quaterniond dq = angle > 1e-12 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega / angle))
                                                : Eigen::Quaterniond(1, 0.5 * omega.x(), 0.5 * omega.y(), 0.5 * omega.z()).normalized();
    const Transform delta = Transform::fromQuaternionTranslation(dq, xi.tail<3>());
    return delta * pose;
}

struct Linearisation {
    Matrix6 H = Matrix6::Zero();
    Vector6 b = Vector6::Zero();
    double cost = 0;
    std::size_t inliers = 0;
    Linearisation operator+(const Linearisation& o) const {
        return {H + o.H, b + o.b, cost + o.cost, inliers + o.inliers};
    }
};

}  // namespace

FineEstimate refine(const PointCloud& source, const PointCloud& target, const Transform& initial, const FineParams& params,
                    const FineProgress& progress) {
    if (!(params.max_correspondence_m > 0)) throw ParameterError("fine: the correspondence distance must be positive");
    if (params.method == FineMethod::Vgicp && !(params.voxel_resolution_m > 0))
        throw ParameterError("VGICP: the voxel resolution must be positive");
    if (params.max_iterations < 1) throw ParameterError("fine: at least one iteration");
    if ((params.method == FineMethod::Gicp || params.method == FineMethod::Vgicp) && params.covariance_neighbours < 3)
        throw ParameterError("GICP / VGICP: a covariance needs at least 3 neighbours (covariance_neighbours)");
    FineEstimate result;
    result.transform = initial;
    if (source.size() < 3 || target.size() < 3) {
        result.validity.reasons.push_back(sentence("Verdict", "fine stage needs at least 3 points on each side"));
        return result;
    }
    if (params.method == FineMethod::IcpPointToPlane && !target.hasNormals())
        throw ParameterError("point-to-plane ICP needs target normals");

    const bool uses_covariances = params.method == FineMethod::Gicp || params.method == FineMethod::Vgicp;
    std::vector<Eigen::Matrix3d> source_cov, target_cov;
    using Clock = std::chrono::steady_clock;
    const auto preparation_start = Clock::now();
    if (uses_covariances) {
        // Side by side: each has serial parts (its k-d tree and grids) that the other's loop fills.
        tbb::parallel_invoke([&] { source_cov = pointCovariances(source, params.covariance_neighbours); },
                             [&] { target_cov = pointCovariances(target, params.covariance_neighbours); });
    }
    // VGICP: the target as voxels holding the mean of their points and of their covariances.
    std::vector<Voxel> voxels;
    std::vector<std::array<std::int32_t, 7>> neighbourhoods;  // per voxel: its DIRECT7 slots, -1 where empty
    VoxelTable table(target.size() / 4 + 16);
    const float inverse_resolution = static_cast<float>(1.0 / params.voxel_resolution_m);
    std::unique_ptr<ann::KdTree3> tree;
    std::unique_ptr<ann::RadiusGrid> grid;
    if (params.method == FineMethod::Vgicp) {
        for (std::size_t i = 0; i < target.size(); ++i) {
            const Eigen::Vector3i cell = voxelOf(target.position(i), inverse_resolution);
            const std::uint32_t slot = table.insert(voxelKey(cell));
            if (slot == voxels.size()) {
                voxels.emplace_back();
                voxels.back().cell = cell;
            }
            voxels[slot].mean += target.position(i).cast<double>();
            voxels[slot].covariance += target_cov[i];
            voxels[slot].count += 1;
        }
        for (Voxel& v : voxels) {
            v.mean /= v.count;
            v.covariance /= v.count;
        }
        // Each voxel's DIRECT7 neighbourhood as slots, once: a source point inside a target voxel
        // then needs one table lookup per linearisation instead of seven.
        neighbourhoods.resize(voxels.size());
        for (std::size_t v = 0; v < voxels.size(); ++v)
            for (int k = 0; k < 7; ++k)
                neighbourhoods[v][static_cast<std::size_t>(k)] =
                    static_cast<std::int32_t>(table.find(voxelKey(voxels[v].cell + kDirect7[k])));
    } else {
        // The nearest target point within the correspondence distance: a grid of that cell size
        // answers from 27 cells, several times faster than the k-d tree's 1-nearest search (on
        // PCL's office keypoints, ICP 108 -> 13 ms). Where the distance is large against the
        // spacing, a cell would hold too many points to scan, and the tree is used.
        grid = std::make_unique<ann::RadiusGrid>(target.positions, static_cast<float>(params.max_correspondence_m));
        constexpr std::size_t kMaxPointsPerCell = 32;
        if (target.size() > kMaxPointsPerCell * grid->cellCount()) {
            grid.reset();
            tree = std::make_unique<ann::KdTree3>(target.positions);
        }
    }
    double max_distance2 = params.max_correspondence_m * params.max_correspondence_m;  // the polish pass narrows it
    const auto iterations_start = Clock::now();
    result.preparation_seconds = std::chrono::duration<double>(iterations_start - preparation_start).count();
    auto finish = [&] { result.iteration_seconds = std::chrono::duration<double>(Clock::now() - iterations_start).count(); };

    // Deterministic reduction: a fixed split tree, so the floating-point sums (and the result) do
    // not depend on how busy the machine is — the same inputs give the same transform.
    auto linearise = [&](const Transform& pose) {
        const Eigen::Matrix3d r = pose.rotationMatrix();
        return tbb::parallel_deterministic_reduce(
            tbb::blocked_range<std::size_t>(0, source.size(), 2048), Linearisation{},
            [&](const tbb::blocked_range<std::size_t>& range, Linearisation acc) {
                std::vector<int> nn;
                std::vector<float> d2;
                for (std::size_t i = range.begin(); i < range.end(); ++i) {
                    const Eigen::Vector3d q = pose.apply(source.position(i).cast<double>());
                    // The source covariance in the target frame, once per point (not per voxel).
                    const Eigen::Matrix3d rotated = uses_covariances ? Eigen::Matrix3d(r * source_cov[i] * r.transpose())
                                                                     : Eigen::Matrix3d::Zero();
                    // The Jacobian of residual d = mean - q is J = [S, -I] with S = skew(q) (a left
                    // perturbation), so JᵀMJ = [[SᵀMS, -SᵀM], [-MS, M]] and JᵀMd = [SᵀMd; -Md]:
                    // written in 3x3 blocks, a third of the work of the 6x6 products.
                    const Eigen::Matrix3d S = skew(q);
                    auto accumulate = [&](const Eigen::Vector3d& mean, const Eigen::Matrix3d& M) {
                        const Eigen::Vector3d d = mean - q;
                        const Eigen::Matrix3d MS = M * S;
                        const Eigen::Vector3d Md = M * d;
                        acc.H.topLeftCorner<3, 3>() += S.transpose() * MS;
                        acc.H.topRightCorner<3, 3>() -= MS.transpose();
                        acc.H.bottomLeftCorner<3, 3>() -= MS;
                        acc.H.bottomRightCorner<3, 3>() += M;
                        acc.b.head<3>() += S.transpose() * Md;
                        acc.b.tail<3>() -= Md;
                        acc.cost += d.dot(Md);
                        ++acc.inliers;
                    };
                    if (params.method == FineMethod::Vgicp) {
                        // The nearest voxel mean among the point's voxel and its six face
                        // neighbours (a point near a voxel border can pair across it), within the
                        // correspondence distance: one pair per point, as small_gicp's Gaussian
                        // voxel map pairs them. Pairing with every voxel of the seven (fast_gicp's
                        // DIRECT7) pulled points along their surfaces towards the voxel means, and
                        // where the means do not surround a point evenly (a scan's edges, a large
                        // room seen in part) the pulls did not cancel: the bench's hall, started
                        // at the truth, drifted 1.4° (seeds 1 and 2: 1.44°, 1.17°); paired with
                        // the nearest, 0.26° and 0.39°, and the office and closet stay at 0.06°.
                        const Eigen::Vector3i cell = voxelOf(q.cast<float>(), inverse_resolution);
                        const std::int64_t own = table.find(voxelKey(cell));
                        std::int64_t nearest = -1;
                        double nearest2 = max_distance2;
                        for (int k = 0; k < 7; ++k) {
                            const std::int64_t slot = own >= 0 ? neighbourhoods[static_cast<std::size_t>(own)][static_cast<std::size_t>(k)]
                                                     : k == 0 ? -1
                                                              : table.find(voxelKey(cell + kDirect7[k]));
                            if (slot < 0) continue;
                            const double distance2 = (voxels[static_cast<std::size_t>(slot)].mean - q).squaredNorm();
                            if (distance2 <= nearest2) {
                                nearest2 = distance2;
                                nearest = slot;
                            }
                        }
                        if (nearest >= 0) {
                            const Voxel& v = voxels[static_cast<std::size_t>(nearest)];
                            accumulate(v.mean, (v.covariance + rotated).inverse());
                        }
                        continue;
                    }
                    const Eigen::Vector3f qf = q.cast<float>();
                    std::size_t j = 0;
                    if (grid) {
                        float nearest2 = std::numeric_limits<float>::infinity();
                        grid->forEachNeighbour(qf.data(), [&](std::uint32_t index, float distance2) {
                            // Ties go to the lower index, so the result does not depend on cell order.
                            if (distance2 < nearest2 || (distance2 == nearest2 && index < j)) {
                                nearest2 = distance2;
                                j = index;
                            }
                        });
                        if (!(nearest2 <= max_distance2)) continue;
                    } else {
                        tree->knn(qf.data(), 1, nn, d2);
                        if (nn.empty() || d2[0] > max_distance2) continue;
                        j = static_cast<std::size_t>(nn[0]);
                    }
                    Eigen::Matrix3d information;
                    if (params.method == FineMethod::IcpPointToPoint) {
                        information = Eigen::Matrix3d::Identity();
                    } else if (params.method == FineMethod::IcpPointToPlane) {
                        const Eigen::Vector3d n = target.normal(j).cast<double>();
                        information = n * n.transpose();
                    } else {
                        information = (target_cov[j] + rotated).inverse();
                    }
                    accumulate(target.position(j).cast<double>(), information);
                }
                return acc;
            },
            [](const Linearisation& a, const Linearisation& b) { return a + b; });
    };

    Transform pose = initial;
    Linearisation current = linearise(pose);
    double lambda = params.initial_lambda;
    double previous_per_inlier = std::numeric_limits<double>::infinity();
    int stalled = 0;
    // VGICP's polish: once converged, the same loop again with pairs only up to a fraction of the
    // correspondence distance (the voxel map and covariances stay).
    const bool polish = params.method == FineMethod::Vgicp && params.polish_correspondence_factor > 0 &&
                        params.polish_correspondence_factor < 1;
    bool polishing = false;
    for (int iteration = 0; iteration < params.max_iterations; ++iteration) {
        if (current.inliers < 6) {
            result.validity.reasons.push_back(sentence("Verdict", "fine stage lost its correspondences (%1 within %2 m)")
                                                  .with(current.inliers, number(params.max_correspondence_m, 3)));
            break;
        }
        // Levenberg-Marquardt: raise the damping until a step lowers the cost.
        bool accepted = false;
        Vector6 step = Vector6::Zero();
        Transform candidate = pose;
        Linearisation next;
        for (int tries = 0; tries < 10 && !accepted; ++tries) {
            const Matrix6 damped = current.H + lambda * Matrix6(current.H.diagonal().asDiagonal()) + 1e-12 * Matrix6::Identity();
            step = damped.ldlt().solve(-current.b);
            // A step below the tolerances changes nothing worth a linearisation: converged. (Before
            // this, reaching the minimum cost ten rejected tries, each a full linearisation.)
            if (step.head<3>().norm() < params.rotation_epsilon_rad && step.tail<3>().norm() < params.translation_epsilon_m) break;
            candidate = exponential(step, pose);
            next = linearise(candidate);
            // Costs over different inlier sets are compared per inlier.
            const double before = current.cost / static_cast<double>(current.inliers);
            const double after = next.inliers ? next.cost / static_cast<double>(next.inliers) : std::numeric_limits<double>::infinity();
            if (after <= before || next.inliers > current.inliers) {
                accepted = true;
                lambda = std::max(lambda / 10.0, 1e-12);
            } else {
                lambda *= 10.0;
            }
        }
        // Converged at this distance: polish, or stop.
        const auto convergedHere = [&] {
            if (!polish || polishing) return true;
            polishing = true;
            max_distance2 *= params.polish_correspondence_factor * params.polish_correspondence_factor;
            current = linearise(pose);
            lambda = params.initial_lambda;
            previous_per_inlier = std::numeric_limits<double>::infinity();
            stalled = 0;
            // Too few close pairs to polish with: the converged pose stands.
            if (current.inliers < 6) {
                max_distance2 /= params.polish_correspondence_factor * params.polish_correspondence_factor;
                current = linearise(pose);
                return true;
            }
            return false;
        };
        if (!accepted) {
            if (!convergedHere()) continue;
            result.converged = true;  // no step improves, or the step is negligible: at a minimum
            break;
        }
        pose = candidate;
        current = next;
        const FineIteration record{current.cost, current.inliers, step.norm()};
        result.history.push_back(record);
        if (progress && !progress(iteration, record)) {
            result.validity.reasons.push_back(cancelledReason());
            result.transform = pose;
            finish();
            return result;
        }
        if (step.head<3>().norm() < params.rotation_epsilon_rad && step.tail<3>().norm() < params.translation_epsilon_m) {
            if (!convergedHere()) continue;
            result.converged = true;
            break;
        }
        // Discrete re-association (nearest voxels, nearest points) can make the last steps
        // oscillate around the minimum: a cost per inlier that no longer changes counts as converged.
        const double per_inlier = current.cost / static_cast<double>(std::max<std::size_t>(current.inliers, 1));
        stalled = std::abs(per_inlier - previous_per_inlier) <= 1e-6 * per_inlier ? stalled + 1 : 0;
        previous_per_inlier = per_inlier;
        if (stalled >= 3) {
            if (!convergedHere()) continue;
            result.converged = true;
            break;
        }
    }
    result.transform = pose;
    finish();
    // Not converging within the iteration budget is a doubt worth saying, not a failure: the
    // pipeline's fitness check decides.
    result.validity.valid = current.inliers >= 6 && (result.validity.reasons.empty() || result.converged);
    if (!result.converged && result.validity.reasons.empty())
        result.validity.reasons.push_back(
            sentence("Verdict", "did not converge in %1 iterations (the result may still be good: see the fitness)").with(params.max_iterations));
    return result;
}

}  // namespace mrc::registration
