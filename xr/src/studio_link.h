// The headset process's line to the studio that started it: a local socket (the studio's
// QLocalServer, owner-only) carrying JSON Lines both ways. Out go the session log's lines (state,
// poses at 10 Hz for a mirror view, switches, slider changes, problems, the end); in come commands:
// {"command": "show", "index": n}, "next", "previous", {"command": "mode", "mode": "opacity"},
// "invert", "stop". A thread of its own does the I/O, so the frame loop never waits on the socket;
// if the studio goes away the session goes on and the log says so.
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mrc::xr {

class StudioLink {
public:
    explicit StudioLink(std::string socket_path);  // connects in the background
    ~StudioLink();                                 // sends what is queued (briefly), then closes
    StudioLink(const StudioLink&) = delete;
    StudioLink& operator=(const StudioLink&) = delete;

    void send(const std::string& json_line);
    std::vector<nlohmann::json> takeCommands();  // those received since the last call
    bool connected() const { return connected_; }
    // A line for the log when something happened to the link ("the studio went away", ...), once.
    std::string takeNotice();

private:
    void run();
    std::string path_;
    std::atomic<bool> stop_{false}, connected_{false};
    std::mutex mutex_;
    std::deque<std::string> outgoing_;
    std::vector<nlohmann::json> incoming_;
    std::string notice_;
    std::thread thread_;
};

}  // namespace mrc::xr
