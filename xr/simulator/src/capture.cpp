#include "capture.h"

#include "mrc/render/image.h"

#include <cstdio>
#include <stdexcept>

namespace mrc::xrsim {

FrameLog::FrameLog(const std::filesystem::path& path) : path_(path) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    out_.open(path, std::ios::app);
    if (!out_) throw std::runtime_error(path.string() + ": cannot open the frame log for writing");
}

void FrameLog::write(const nlohmann::json& line) {
    out_ << line.dump() << '\n';
    out_.flush();
}

std::filesystem::path writeEyeCapture(const std::filesystem::path& dir, std::uint64_t frame, int eye,
                                      const std::vector<std::uint8_t>& rgba, std::uint32_t width, std::uint32_t height) {
    std::filesystem::create_directories(dir);
    char name[64];
    std::snprintf(name, sizeof name, "frame-%06llu-%s.png", static_cast<unsigned long long>(frame), eye == 0 ? "left" : "right");
    render::RenderImage image;
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.rgba = rgba;
    const std::filesystem::path path = dir / name;
    render::writePng(path.string(), image);
    return path;
}

}  // namespace mrc::xrsim
