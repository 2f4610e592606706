// The drawing pieces the charts share (plots.cpp, the study report's figures): OpenCV's Hershey
// text, the viridis-like ramp, number formats and PNG writing that throws FileError.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <string>

namespace mrc::eval::plots::draw {

inline const cv::Scalar kBlack(0, 0, 0), kGrey(150, 150, 150), kLightGrey(225, 225, 225), kWhite(255, 255, 255);
inline constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale = 0.45, bool centred = false, const cv::Scalar& colour = kBlack);
// Tick labels with as many decimals as their step needs.
std::string formatTick(double v, double step);
// Two decimals below 10, one below 100, none above.
std::string format(double v);
void write(const std::string& path, const cv::Mat& image);
// Viridis-like ramp from dark blue (t = 0) to yellow (t = 1), BGR.
cv::Scalar ramp(double t);

}  // namespace mrc::eval::plots::draw
