#include "mrc/metrics/ssim.h"

#include "image_planes.h"
#include "mrc/util/error.h"

#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>

namespace mrc::metrics {

namespace {

// On luma planes (CV_64F, equal sizes): the SSIM map's mean over the valid region (where `keep`,
// CV_8U of the same size, is non-zero when given); `cs` gets the contrast-structure term's mean.
double ssimOfPlanes(const cv::Mat& x, const cv::Mat& y, const SsimParams& p, double* cs,
                    const cv::Mat& keep = cv::Mat()) {
    const int r = p.window_px / 2;
    if (x.rows <= 2 * r || x.cols <= 2 * r)
        throw ParameterError("SSIM needs images larger than its " + std::to_string(p.window_px) +
                             "-pixel window");
    // The window is separable: one normalised 1-D Gaussian each way. The valid region does not
    // depend on the border mode. The five moments are filtered, then the map is summed in one
    // pass (no image-sized temporaries: at 4.5 megapixels they cost more than the filtering).
    const cv::Mat g = cv::getGaussianKernel(p.window_px, p.sigma_px, CV_64F);
    cv::Mat xx(x.size(), CV_64F), yy(x.size(), CV_64F), xy(x.size(), CV_64F);
    for (int row = 0; row < x.rows; ++row) {
        const double *a = x.ptr<double>(row), *b = y.ptr<double>(row);
        double *pxx = xx.ptr<double>(row), *pyy = yy.ptr<double>(row), *pxy = xy.ptr<double>(row);
        for (int col = 0; col < x.cols; ++col) {
            pxx[col] = a[col] * a[col];
            pyy[col] = b[col] * b[col];
            pxy[col] = a[col] * b[col];
        }
    }
    const auto filter = [&](const cv::Mat& m) {
        cv::Mat out;
        cv::sepFilter2D(m, out, CV_64F, g, g, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        return out;
    };
    const cv::Mat mx = filter(x), my = filter(y), sxx = filter(xx), syy = filter(yy), sxy = filter(xy);
    const double c1 = std::pow(p.k1 * p.data_range, 2), c2 = std::pow(p.k2 * p.data_range, 2);
    double sum = 0, cs_sum = 0;
    std::size_t counted = 0;
    for (int row = r; row < x.rows - r; ++row) {
        const double *a = mx.ptr<double>(row), *b = my.ptr<double>(row), *vx = sxx.ptr<double>(row),
                     *vy = syy.ptr<double>(row), *cv_ = sxy.ptr<double>(row);
        const std::uint8_t* k = keep.empty() ? nullptr : keep.ptr<std::uint8_t>(row);
        double row_sum = 0, row_cs = 0;
        for (int col = r; col < x.cols - r; ++col) {
            if (k && !k[col]) continue;
            const double varx = vx[col] - a[col] * a[col], vary = vy[col] - b[col] * b[col],
                         cov = cv_[col] - a[col] * b[col];
            const double contrast_structure = (2 * cov + c2) / (varx + vary + c2);
            row_cs += contrast_structure;
            row_sum +=
                (2 * a[col] * b[col] + c1) / (a[col] * a[col] + b[col] * b[col] + c1) * contrast_structure;
            ++counted;
        }
        sum += row_sum;
        cs_sum += row_cs;
    }
    if (counted == 0) throw ParameterError("SSIM: the mask keeps no pixel of the valid region");
    if (cs) *cs = cs_sum / static_cast<double>(counted);
    return sum / static_cast<double>(counted);
}

}  // namespace

double ssim(const Image& a, const Image& b, const SsimParams& params, const std::vector<std::uint8_t>* mask) {
    detail::checkPair(a, b, "SSIM");
    return ssimOfPlanes(detail::luma(a), detail::luma(b), params, nullptr,
                        detail::maskPlane(mask, a, "SSIM"));
}

namespace {

constexpr std::array<double, 5> kWeights = {0.0448, 0.2856, 0.3001, 0.2363, 0.1333};

int smallestSide(const SsimParams& p) { return p.window_px << (kWeights.size() - 1); }

// The next scale: means of 2 × 2 blocks (Wang's MATLAB: a 2 × 2 box filter, 'symmetric', then
// every second pixel; an odd last row or column is averaged with itself).
cv::Mat halve(const cv::Mat& m) {
    cv::Mat out((m.rows + 1) / 2, (m.cols + 1) / 2, CV_64F);
    for (int r = 0; r < out.rows; ++r) {
        const double* a = m.ptr<double>(2 * r);
        const double* b = m.ptr<double>(std::min(2 * r + 1, m.rows - 1));
        double* o = out.ptr<double>(r);
        for (int c = 0; c < out.cols; ++c) {
            const int c1 = std::min(2 * c + 1, m.cols - 1);
            o[c] = 0.25 * (a[2 * c] + a[c1] + b[2 * c] + b[c1]);
        }
    }
    return out;
}

// MS-SSIM from the first scale's SSIM mean and contrast-structure mean onwards.
double msSsimFrom(cv::Mat x, cv::Mat y, double first_cs, const SsimParams& params) {
    // A negative mean (anti-correlated structure) has no real power: Wang's code gives complex
    // numbers there; it counts as 0, the least similar.
    double product = std::pow(std::max(first_cs, 0.0), kWeights[0]);
    for (std::size_t scale = 1; scale < kWeights.size(); ++scale) {
        x = halve(x);
        y = halve(y);
        double cs = 0;
        const double s = ssimOfPlanes(x, y, params, &cs);
        product *= std::pow(std::max(scale + 1 < kWeights.size() ? cs : s, 0.0), kWeights[scale]);
    }
    return product;
}

}  // namespace

double msSsim(const Image& a, const Image& b, const SsimParams& params) {
    detail::checkPair(a, b, "MS-SSIM");
    if (std::min(a.width, a.height) < smallestSide(params))
        throw ParameterError("MS-SSIM needs images of at least " + std::to_string(smallestSide(params)) +
                             " pixels on the shorter side (five scales of an " +
                             std::to_string(params.window_px) + "-pixel window); these are " +
                             std::to_string(a.width) + "x" + std::to_string(a.height));
    const cv::Mat x = detail::luma(a), y = detail::luma(b);
    double cs = 0;
    ssimOfPlanes(x, y, params, &cs);
    return msSsimFrom(x, y, cs, params);
}

SsimScores ssimScores(const Image& a, const Image& b, const SsimParams& params,
                      const std::vector<std::uint8_t>* mask) {
    detail::checkPair(a, b, "SSIM");
    const cv::Mat x = detail::luma(a), y = detail::luma(b);
    SsimScores scores;
    double cs = 0;
    scores.ssim = ssimOfPlanes(x, y, params, &cs, detail::maskPlane(mask, a, "SSIM"));
    scores.ms_ssim = !mask && std::min(a.width, a.height) >= smallestSide(params)
                         ? msSsimFrom(x, y, cs, params)
                         : std::nan("");
    return scores;
}

}  // namespace mrc::metrics
