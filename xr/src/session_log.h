// The headset session's log, JSON Lines (docs/headset.md lists the kinds): the session's start,
// head and controller poses at 10 Hz with the slider and frame times, every switch of
// reconstruction or slider mode, problems, and the end with its reason. A thread of its own
// writes and flushes each line, so the frame loop never waits on the disk and a crash loses at
// most the line being written.
#pragma once

#include <nlohmann/json.hpp>

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <thread>

namespace mrc::xr {

class SessionLog {
public:
    explicit SessionLog(const std::filesystem::path& path);  // empty path: lines are dropped; throws naming the file
    ~SessionLog();                                          // writes what is queued, then closes
    SessionLog(const SessionLog&) = delete;
    SessionLog& operator=(const SessionLog&) = delete;
    void write(nlohmann::json line);  // adds "t_s", seconds since the log opened
    // Also hands every line to `tee` (the studio link), in the caller's thread.
    void setTee(std::function<void(const std::string&)> tee) { tee_ = std::move(tee); }

private:
    void run();
    std::ofstream out_;
    std::function<void(const std::string&)> tee_;
    bool enabled_ = false;
    std::chrono::steady_clock::time_point start_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::string> queue_;
    bool stopping_ = false;
    std::thread writer_;
};

}  // namespace mrc::xr
