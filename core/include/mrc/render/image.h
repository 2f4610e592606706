// What the renderer gives back: 8-bit RGBA (rows top to bottom) and a depth image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mrc::render {

struct RenderImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top
    std::vector<float> depth;        // eye-space distance along -z, m; +inf where nothing opaque or no splat
    std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
    const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

void writePng(const std::string& path, const RenderImage& image);  // RGB (opaque); throws FileError

// Peak signal-to-noise ratio of the RGB channels, dB (infinity when identical).
double psnrRgb(const RenderImage& a, const RenderImage& b);

}  // namespace mrc::render
