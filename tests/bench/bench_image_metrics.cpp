// Image metrics on a Quest 3 sized pair (2064 x 2208, one eye's see-through screenshot): our SSIM
// (Wang's definition) against the OpenCV tutorial's GaussianBlur-based SSIM (its "getMSSIM",
// per channel, as OpenCV's documentation shows it), our PSNR against cv::PSNR, and our MS-SSIM
// and FLIP; then the visual-consistency evaluation of 30 views x 5 reconstructions at that size.
// Median of 5 runs each, measured in the same run. ./mrc bench runs it.
#include "mrc/eval/visual_consistency.h"
#include "mrc/io/image.h"
#include "mrc/metrics/flip.h"
#include "mrc/metrics/image_metrics.h"
#include "mrc/metrics/ssim.h"
#include "mrc/util/allocator_tuning.h"

#include <tbb/parallel_for.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <thread>
#include <vector>

namespace {

double medianSeconds(const std::function<void()>& run, int repeats = 5) {
    std::vector<double> t;
    for (int k = 0; k < repeats; ++k) {
        const auto start = std::chrono::steady_clock::now();
        run();
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

// The OpenCV tutorial's SSIM ("Similarity check (PSNR and SSIM) on the GPU"/"Video Input with
// OpenCV and similarity measurement"): float images, GaussianBlur(11 x 11, 1.5), per channel.
cv::Scalar opencvTutorialSsim(const cv::Mat& i1, const cv::Mat& i2) {
    const double C1 = 6.5025, C2 = 58.5225;
    cv::Mat I1, I2;
    i1.convertTo(I1, CV_32F);
    i2.convertTo(I2, CV_32F);
    cv::Mat I2_2 = I2.mul(I2), I1_2 = I1.mul(I1), I1_I2 = I1.mul(I2);
    cv::Mat mu1, mu2;
    cv::GaussianBlur(I1, mu1, cv::Size(11, 11), 1.5);
    cv::GaussianBlur(I2, mu2, cv::Size(11, 11), 1.5);
    cv::Mat mu1_2 = mu1.mul(mu1), mu2_2 = mu2.mul(mu2), mu1_mu2 = mu1.mul(mu2);
    cv::Mat sigma1_2, sigma2_2, sigma12;
    cv::GaussianBlur(I1_2, sigma1_2, cv::Size(11, 11), 1.5);
    sigma1_2 -= mu1_2;
    cv::GaussianBlur(I2_2, sigma2_2, cv::Size(11, 11), 1.5);
    sigma2_2 -= mu2_2;
    cv::GaussianBlur(I1_I2, sigma12, cv::Size(11, 11), 1.5);
    sigma12 -= mu1_mu2;
    cv::Mat t1 = 2 * mu1_mu2 + C1, t2 = 2 * sigma12 + C2, t3 = t1.mul(t2);
    t1 = mu1_2 + mu2_2 + C1;
    t2 = sigma1_2 + sigma2_2 + C2;
    t1 = t1.mul(t2);
    cv::Mat ssim_map;
    cv::divide(t3, t1, ssim_map);
    return cv::mean(ssim_map);
}

mrc::Image toImage(const cv::Mat& bgr) {
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return mrc::Image{rgb.cols, rgb.rows, 3, std::vector<std::uint8_t>(rgb.data, rgb.data + rgb.total() * 3),
                      ""};
}

}  // namespace

int main() {
    mrc::keepLargeAllocationsInTheHeap();  // as mrcompare does
    const std::string photo = std::string(MRC_SHARED_DATA_DIR) + "/images/metrics/astronaut.png";
    cv::Mat a = cv::imread(photo, cv::IMREAD_COLOR);
    if (a.empty()) {
        std::printf("MRC-SKIPPED: %s not found\n", photo.c_str());
        return 0;
    }
    cv::resize(a, a, cv::Size(2064, 2208), 0, 0, cv::INTER_CUBIC);
    cv::Mat b;
    cv::GaussianBlur(a, b, cv::Size(0, 0), 1.5);
    const mrc::Image ia = toImage(a), ib = toImage(b);
    std::printf("image metrics on a 2064 x 2208 RGB pair (median of 5), %u threads\n",
                std::max(1u, std::thread::hardware_concurrency()));
    double ours = 0, theirs = 0, v1 = 0, v2 = 0;
    theirs = medianSeconds([&] { v1 = opencvTutorialSsim(a, b)[0]; });
    ours = medianSeconds([&] { v2 = mrc::metrics::ssim(ia, ib); });
    std::printf(
        "  SSIM (ours, Wang, luma)            %7.3f s  (%.6f)\n  SSIM (OpenCV tutorial, per channel) %7.3f s "
        " (%.6f, channel 1)\n  ratio ours / OpenCV tutorial: %.2f\n",
        ours, v2, theirs, v1, ours / theirs);
    theirs = medianSeconds([&] { v1 = cv::PSNR(a, b); });
    ours = medianSeconds([&] { v2 = mrc::metrics::psnr(ia, ib); });
    std::printf("  PSNR (ours) %.3f s, cv::PSNR %.3f s (%.6f, %.6f dB), ratio %.2f\n", ours, theirs, v2, v1,
                ours / theirs);
    const double ms = medianSeconds([&] { v1 = mrc::metrics::msSsim(ia, ib); }, 3);
    const double flip = medianSeconds([&] { v2 = mrc::metrics::flip(ia, ib).mean; }, 3);
    std::printf("  MS-SSIM %.3f s (%.6f); FLIP %.3f s (%.6f)\n", ms, v1, flip, v2);

    // 30 views x 5 reconstructions at this size, through the evaluation (maps written).
    const auto dir = std::filesystem::temp_directory_path() / "mrc_bench_visual";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "images");
    std::vector<mrc::eval::ReconstructionRenders> renders;
    const char* names[] = {"r0", "r1", "r2", "r3", "r4"};
    for (const char* name : names) {
        std::filesystem::create_directories(dir / name);
        renders.push_back({name, (dir / name).string()});
    }
    for (int v = 0; v < 30; ++v) {
        char name[32];
        std::snprintf(name, sizeof name, "view%02d.png", v);
        cv::Mat view;
        cv::flip(a, view, v % 2);
        cv::imwrite((dir / "images" / name).string(), view);
        for (int r = 0; r < 5; ++r) {
            cv::Mat render;
            cv::GaussianBlur(view, render, cv::Size(0, 0), 0.5 + r);
            cv::imwrite((dir / names[r] / name).string(), render);
        }
    }
    auto start = std::chrono::steady_clock::now();
    const auto report =
        mrc::eval::evaluateVisualConsistency(renders, (dir / "images").string(), "", (dir / "out").string());
    std::printf(
        "  eval visual: %zu views of 2064 x 2208 in %.1f s (reading the PNGs, all four metrics, FLIP maps "
        "written)\n",
        report.views.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    start = std::chrono::steady_clock::now();
    mrc::eval::VisualParams no_maps;
    no_maps.write_maps = false;
    mrc::eval::evaluateVisualConsistency(renders, (dir / "images").string(), "", (dir / "out2").string(),
                                         no_maps);
    std::printf("  the same without the FLIP maps: %.1f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    start = std::chrono::steady_clock::now();
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
        if (entry.path().extension() == ".png" && entry.path().string().find("/out") == std::string::npos)
            files.push_back(entry.path().string());
    tbb::parallel_for(std::size_t(0), files.size(), [&](std::size_t k) { mrc::io::readImage(files[k]); });
    std::printf("  reading the %zu PNGs alone: %.1f s\n", files.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::filesystem::remove_all(dir);
    return 0;
}
