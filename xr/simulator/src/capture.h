// What a headless run leaves behind: PNG captures of the composited eyes at the frames the input
// script names (DIR/frame-000120-left.png, ...-right.png) and a JSON Lines log, one object per
// line: a "session" line at each session's start, a "frame" line per xrEndFrame (times, blend
// mode, layers with their types, flags, spaces and sub-images), "state" lines for each session
// state change. Lines are flushed as written, so a crashed application still leaves its log.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace mrc::xrsim {

class FrameLog {
public:
    explicit FrameLog(const std::filesystem::path& path);  // appends; throws std::runtime_error naming the file
    void write(const nlohmann::json& line);

private:
    std::filesystem::path path_;
    std::ofstream out_;
};

// Writes one eye's capture (RGBA rows top to bottom, stored as RGB); returns the file written.
std::filesystem::path writeEyeCapture(const std::filesystem::path& dir, std::uint64_t frame, int eye,
                                      const std::vector<std::uint8_t>& rgba, std::uint32_t width, std::uint32_t height);

// A headset screenshot of the left eye as a Meta Quest takes one: a file named by the local time,
// DIR/com.mrcompare.simulator-YYYYMMDD-HHMMSS.png (a second one within that second gets "-2", ...).
std::filesystem::path writeHeadsetScreenshot(const std::filesystem::path& dir, const std::vector<std::uint8_t>& rgba,
                                             std::uint32_t width, std::uint32_t height);

}  // namespace mrc::xrsim
