#include "mrc/metrics/flip.h"

#include "image_planes.h"
#include "mrc/util/error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <memory>
#include <vector>

namespace mrc::metrics {

namespace {

// sRGB's linear RGB to XYZ (D65) and back, as FLIP takes them.
constexpr double kToXyz[3][3] = {{0.41239079926595, 0.35758433938387, 0.18048078840183},
                                 {0.21263900587151, 0.71516867876775, 0.07219231536073},
                                 {0.01933081871559, 0.11919477979462, 0.95053215224966}};
constexpr double kToRgb[3][3] = {{3.24096994190452, -1.53738317757009, -0.498610760293},
                                 {-0.96924363628087, 1.87596750150772, 0.041555057407175},
                                 {0.055630079696993, -0.20397695888897, 1.056971514242878}};
// The reference white: XYZ of linear RGB (1, 1, 1).
constexpr std::array<double, 3> kWhite = {kToXyz[0][0] + kToXyz[0][1] + kToXyz[0][2],
                                          kToXyz[1][0] + kToXyz[1][1] + kToXyz[1][2],
                                          kToXyz[2][0] + kToXyz[2][1] + kToXyz[2][2]};

double linearFromSrgb(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

std::array<double, 3> xyzOf(const std::array<double, 3>& rgb) {
    std::array<double, 3> xyz{};
    for (int i = 0; i < 3; ++i)
        xyz[i] = kToXyz[i][0] * rgb[0] + kToXyz[i][1] * rgb[1] + kToXyz[i][2] * rgb[2];
    return xyz;
}

// CIELAB of linear RGB with Hunt's adjustment (chroma scaled by 0.01 L*), for one colour (the
// per-pixel conversion works on whole rows, in flip()).
std::array<float, 3> huntLab(const std::array<float, 3>& rgb) {
    constexpr float d = 6.0f / 29.0f, d3 = d * d * d, slope = 1.0f / (3 * d * d), offset = 4.0f / 29.0f;
    float f[3];
    for (int i = 0; i < 3; ++i) {
        const float t = static_cast<float>(
            (kToXyz[i][0] * rgb[0] + kToXyz[i][1] * rgb[1] + kToXyz[i][2] * rgb[2]) / kWhite[i]);
        f[i] = t > d3 ? std::cbrt(t) : t * slope + offset;
    }
    const float L = 116 * f[1] - 16;
    return {L, 0.01f * L * 500 * (f[0] - f[1]), 0.01f * L * 200 * (f[1] - f[2])};
}

float hyab(const std::array<float, 3>& a, const std::array<float, 3>& b) {
    const float da = a[1] - b[1], db = a[2] - b[2];
    return std::fabs(a[0] - b[0]) + std::sqrt(da * da + db * db);
}

struct YcxczPlanes {
    cv::Mat y, cx, cz;  // Y = 116 Y/Yn − 16, Cx = 500 (X/Xn − Y/Yn), Cz = 200 (Y/Yn − Z/Zn)
};

// Single precision planes, as FLIP's own tool keeps them (its means agree to 1e-6 with double).
YcxczPlanes ycxcz(const Image& image) {
    // 8-bit sRGB to linear through a table: the same 256 values every pixel would compute.
    std::array<double, 256> linear{};
    for (int v = 0; v < 256; ++v) linear[static_cast<std::size_t>(v)] = linearFromSrgb(v / 255.0);
    YcxczPlanes p{cv::Mat(image.height, image.width, CV_32F), cv::Mat(image.height, image.width, CV_32F),
                  cv::Mat(image.height, image.width, CV_32F)};
    const int channels = image.channels;
    tbb::parallel_for(0, image.height, [&](int r) {
        const std::uint8_t* px = image.pixels.data() + static_cast<std::size_t>(r) * image.width * channels;
        float *Yp = p.y.ptr<float>(r), *Xp = p.cx.ptr<float>(r), *Zp = p.cz.ptr<float>(r);
        for (int c = 0; c < image.width; ++c, px += channels) {
            const double R = linear[px[0]], G = linear[channels < 3 ? px[0] : px[1]],
                         B = linear[channels < 3 ? px[0] : px[2]];
            const auto xyz = xyzOf({R, G, B});
            const double X = xyz[0] / kWhite[0], Y = xyz[1] / kWhite[1], Z = xyz[2] / kWhite[2];
            Yp[c] = static_cast<float>(116 * Y - 16);
            Xp[c] = static_cast<float>(500 * (X - Y));
            Zp[c] = static_cast<float>(200 * (Y - Z));
        }
    });
    return p;
}

cv::Mat separable(const cv::Mat& image, const cv::Mat& along_x, const cv::Mat& along_y) {
    cv::Mat out;
    cv::sepFilter2D(image, out, CV_32F, along_x, along_y, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    return out;
}

// One channel's contrast sensitivity: a1 √(π/b1) e^(−π² d²/b1) + a2 √(π/b2) e^(−π² d²/b2), d in
// degrees, normalised to sum 1 over the kernel; each Gaussian is separable. The radius covers the
// widest of all channels' Gaussians (3 σ), as FLIP sizes it.
cv::Mat contrastSensitivity(const cv::Mat& image, double a1, double b1, double a2, double b2, double ppd) {
    const int radius = static_cast<int>(std::ceil(3 * std::sqrt(0.04 / (2 * M_PI * M_PI)) * ppd));
    const auto gaussian = [&](double b) {
        cv::Mat g(2 * radius + 1, 1, CV_64F);
        for (int x = -radius; x <= radius; ++x)
            g.at<double>(x + radius) = std::exp(-M_PI * M_PI * (x / ppd) * (x / ppd) / b);
        return g;
    };
    const cv::Mat g1 = gaussian(b1), g2 = gaussian(b2);
    const double w1 = a1 * std::sqrt(M_PI / b1), w2 = a2 * std::sqrt(M_PI / b2);
    const double s1 = cv::sum(g1)[0], s2 = cv::sum(g2)[0];
    const double total = w1 * s1 * s1 + w2 * s2 * s2;
    cv::Mat out = separable(image, g1, g1) * (w1 / total);
    if (a2 != 0) out += separable(image, g2, g2) * (w2 / total);
    return out;
}

// Edge (first derivative) and point (second derivative) magnitudes of a luminance plane.
struct Features {
    cv::Mat edges, points;
};

Features features(const cv::Mat& luminance, double ppd) {
    const double sd = 0.5 * 0.082 * ppd;
    const int radius = static_cast<int>(std::ceil(3 * sd));
    cv::Mat g(2 * radius + 1, 1, CV_64F), first(2 * radius + 1, 1, CV_64F), second(2 * radius + 1, 1, CV_64F);
    for (int x = -radius; x <= radius; ++x) {
        const double gx = std::exp(-(x * x) / (2 * sd * sd));
        g.at<double>(x + radius) = gx;
        first.at<double>(x + radius) = -x * gx;
        second.at<double>(x + radius) = (x * x / (sd * sd) - 1) * gx;
    }
    // The 2-D kernels h(x) g(y): their positive and negative weights each sum to 1 (the sign of a
    // weight depends on x only, so the scaled kernel stays separable).
    const double g_sum = cv::sum(g)[0];
    const auto normalise = [&](cv::Mat& h) {
        double positive = 0, negative = 0;
        for (int k = 0; k < h.rows; ++k)
            (h.at<double>(k) > 0 ? positive : negative) += std::fabs(h.at<double>(k));
        for (int k = 0; k < h.rows; ++k)
            h.at<double>(k) /= (h.at<double>(k) > 0 ? positive : negative) * g_sum;
    };
    normalise(first);
    normalise(second);
    Features f;
    cv::magnitude(separable(luminance, first, g), separable(luminance, g, first), f.edges);
    cv::magnitude(separable(luminance, second, g), separable(luminance, g, second), f.points);
    return f;
}

}  // namespace

// An image as FLIP compares it: its filtered colours as Hunt-adjusted CIELAB planes and its
// edge and point magnitudes.
struct FlipPlanes {
    int width = 0, height = 0, channels = 0;
    double ppd = 0;
    std::array<cv::Mat, 3> lab;  // CV_32F
    Features features;
};

namespace {

std::shared_ptr<const FlipPlanes> prepare(const Image& image, double ppd) {
    auto p = std::make_shared<FlipPlanes>();
    p->width = image.width;
    p->height = image.height;
    p->channels = image.channels;
    p->ppd = ppd;
    const YcxczPlanes planes = ycxcz(image);
    const std::array<cv::Mat, 3> f = {contrastSensitivity(planes.y, 1, 0.0047, 0, 1e-5, ppd),
                                      contrastSensitivity(planes.cx, 1, 0.0053, 0, 1e-5, ppd),
                                      contrastSensitivity(planes.cz, 34.1, 0.04, 13.5, 0.025, ppd)};
    p->features = features((planes.y + 16) / 116, ppd);
    for (auto& m : p->lab) m.create(image.height, image.width, CV_32F);
    // Per row, in parallel: filtered YCxCz back to linear RGB clamped to what a display shows, XYZ
    // over white, then CIELAB; the cube roots go through OpenCV's vectorised pow on whole rows
    // (scalar cbrtf was a fifth of FLIP's time).
    constexpr float d = 6.0f / 29.0f, d3 = d * d * d, slope = 1.0f / (3 * d * d), offset = 4.0f / 29.0f;
    const int width = image.width;
    tbb::parallel_for(tbb::blocked_range<int>(0, image.height), [&](const tbb::blocked_range<int>& rows) {
        cv::Mat t(3, width, CV_32F), cube;
        for (int row = rows.begin(); row != rows.end(); ++row) {
            const float *Y = f[0].ptr<float>(row), *Cx = f[1].ptr<float>(row), *Cz = f[2].ptr<float>(row);
            float* out[3] = {t.ptr<float>(0), t.ptr<float>(1), t.ptr<float>(2)};
            for (int col = 0; col < width; ++col) {
                const double Yy = (Y[col] + 16.0) / 116;
                const double xyz[3] = {(Cx[col] / 500.0 + Yy) * kWhite[0], Yy * kWhite[1],
                                       (Yy - Cz[col] / 200.0) * kWhite[2]};
                double rgb[3];
                for (int i = 0; i < 3; ++i)
                    rgb[i] = std::clamp(kToRgb[i][0] * xyz[0] + kToRgb[i][1] * xyz[1] + kToRgb[i][2] * xyz[2],
                                        0.0, 1.0);
                for (int i = 0; i < 3; ++i)
                    out[i][col] = static_cast<float>(
                        (kToXyz[i][0] * rgb[0] + kToXyz[i][1] * rgb[1] + kToXyz[i][2] * rgb[2]) / kWhite[i]);
            }
            cv::pow(t, 1.0 / 3.0, cube);
            float *L = p->lab[0].ptr<float>(row), *A = p->lab[1].ptr<float>(row),
                  *B = p->lab[2].ptr<float>(row);
            for (int col = 0; col < width; ++col) {
                float fx[3];
                for (int i = 0; i < 3; ++i) {
                    const float v = out[i][col];
                    fx[i] = v > d3 ? cube.ptr<float>(i)[col] : v * slope + offset;
                }
                L[col] = 116 * fx[1] - 16;
                A[col] = 0.01f * L[col] * 500 * (fx[0] - fx[1]);
                B[col] = 0.01f * L[col] * 200 * (fx[1] - fx[2]);
            }
        }
    });
    return p;
}

FlipResult compare(const FlipPlanes& r, const FlipPlanes& t, const cv::Mat& keep) {
    constexpr double qc = 0.7, pc = 0.4, pt = 0.95, qf = 0.5;
    const double cmax = std::pow(static_cast<double>(hyab(huntLab({0, 1, 0}), huntLab({0, 0, 1}))), qc);
    FlipResult result;
    result.width = r.width;
    result.height = r.height;
    result.error.resize(static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height));
    // Per row, in parallel, the powers through OpenCV's vectorised pow, log and exp (scalar powf was
    // the largest cost); each row's sum is kept and the rows added in order, so the mean is the
    // same on any machine.
    const int width = r.width;
    std::vector<double> row_sum(static_cast<std::size_t>(r.height), 0.0);
    std::vector<std::size_t> row_kept(static_cast<std::size_t>(r.height), 0);
    tbb::parallel_for(tbb::blocked_range<int>(0, r.height), [&](const tbb::blocked_range<int>& rows) {
        cv::Mat e(1, width, CV_32F), e_power, colour(1, width, CV_32F), exponent(1, width, CV_32F), power;
        for (int row = rows.begin(); row != rows.end(); ++row) {
            float* ep = e.ptr<float>(0);
            const float *L1 = r.lab[0].ptr<float>(row), *A1 = r.lab[1].ptr<float>(row),
                        *B1 = r.lab[2].ptr<float>(row);
            const float *L2 = t.lab[0].ptr<float>(row), *A2 = t.lab[1].ptr<float>(row),
                        *B2 = t.lab[2].ptr<float>(row);
            for (int col = 0; col < width; ++col) {  // HyAB
                const float da = A1[col] - A2[col], db = B1[col] - B2[col];
                ep[col] = std::fabs(L1[col] - L2[col]) + std::sqrt(da * da + db * db);
            }
            cv::pow(e, qc, e_power);
            const float* epw = e_power.ptr<float>(0);
            // The redistributed colour error and the feature exponent 1 − (ΔF / √2)^qf (qf = 0.5: a square
            // root).
            static_assert(qf == 0.5);
            float *cp = colour.ptr<float>(0), *xp = exponent.ptr<float>(0);
            const float *edge_r = r.features.edges.ptr<float>(row),
                        *edge_t = t.features.edges.ptr<float>(row),
                        *point_r = r.features.points.ptr<float>(row),
                        *point_t = t.features.points.ptr<float>(row);
            for (int col = 0; col < width; ++col) {
                const double v = ep[col] > 0 ? epw[col] : 0.0;  // exp(log 0) is not exactly 0
                cp[col] =
                    static_cast<float>(v < pc * cmax ? pt / (pc * cmax) * v
                                                     : pt + (v - pc * cmax) / (cmax - pc * cmax) * (1 - pt));
                xp[col] = 1.0f - std::sqrt(std::max(std::fabs(edge_r[col] - edge_t[col]),
                                                    std::fabs(point_r[col] - point_t[col])) *
                                           static_cast<float>(M_SQRT1_2));
            }
            // colour^exponent = exp(exponent · log colour); 0^p is 0 (p > 0) or 1, as pow has it.
            cv::log(cv::max(colour, 1e-30f), power);
            cv::exp(power.mul(exponent), power);
            const float* pw = power.ptr<float>(0);
            const std::uint8_t* kept_here = keep.empty() ? nullptr : keep.ptr<std::uint8_t>(row);
            float* out = result.error.data() + static_cast<std::size_t>(row) * width;
            double sum = 0;
            std::size_t kept = 0;
            for (int col = 0; col < width; ++col) {
                const float value = cp[col] > 0 ? pw[col] : xp[col] > 0 ? 0.0f : 1.0f;
                out[col] = value;
                if (!kept_here || kept_here[col]) {
                    sum += value;
                    ++kept;
                }
            }
            row_sum[static_cast<std::size_t>(row)] = sum;
            row_kept[static_cast<std::size_t>(row)] = kept;
        }
    });
    double sum = 0;
    std::size_t kept = 0;
    for (std::size_t k = 0; k < row_sum.size(); ++k) {
        sum += row_sum[k];
        kept += row_kept[k];
    }
    if (kept == 0) throw ParameterError("FLIP: the mask keeps no pixel");
    result.mean = sum / static_cast<double>(kept);
    return result;
}

void checkPpd(const FlipParams& params) {
    if (!(params.pixels_per_degree > 0) || !std::isfinite(params.pixels_per_degree))
        throw ParameterError("FLIP needs a positive number of pixels per degree");
}

}  // namespace

FlipReference::FlipReference(const Image& reference, const FlipParams& params) {
    if (reference.width <= 0 || reference.height <= 0 || reference.pixels.empty())
        throw ParameterError("FLIP of an empty image");
    checkPpd(params);
    planes_ = prepare(reference, params.pixels_per_degree);
}

FlipResult FlipReference::compare(const Image& test, const std::vector<std::uint8_t>* mask) const {
    detail::checkShape(planes_->width, planes_->height, planes_->channels, test, "FLIP");
    const cv::Mat keep = detail::maskPlane(mask, test, "FLIP");
    return metrics::compare(*planes_, *prepare(test, planes_->ppd), keep);
}

FlipResult flip(const Image& reference, const Image& test, const FlipParams& params,
                const std::vector<std::uint8_t>* mask) {
    detail::checkPair(reference, test, "FLIP");
    checkPpd(params);
    return FlipReference(reference, params).compare(test, mask);
}

}  // namespace mrc::metrics
