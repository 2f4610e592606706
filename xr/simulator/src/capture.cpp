#include "capture.h"

#include "mrc/render/image.h"

#include <cstdio>
#include <ctime>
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

std::filesystem::path writeHeadsetScreenshot(const std::filesystem::path& dir, const std::vector<std::uint8_t>& rgba,
                                             std::uint32_t width, std::uint32_t height) {
    std::filesystem::create_directories(dir);
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
    std::filesystem::path path = dir / (std::string("com.mrcompare.simulator-") + stamp + ".png");
    for (int n = 2; std::filesystem::exists(path); ++n)
        path = dir / (std::string("com.mrcompare.simulator-") + stamp + "-" + std::to_string(n) + ".png");
    render::RenderImage image;
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.rgba = rgba;
    render::writePng(path.string(), image);
    return path;
}

}  // namespace mrc::xrsim
