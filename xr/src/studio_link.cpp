#include "studio_link.h"

#include "studio_socket.h"

#include <chrono>
#include <memory>

namespace mrc::xr {

StudioLink::StudioLink(std::string socket_path) : path_(std::move(socket_path)) {
    thread_ = std::thread([this] { run(); });
}

StudioLink::~StudioLink() {
    // Give the last lines (the end) a moment to leave.
    for (int i = 0; i < 50; ++i) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (outgoing_.empty() || !connected_) break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    stop_ = true;
    thread_.join();
}

void StudioLink::send(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (outgoing_.size() < 10000) outgoing_.push_back(line + "\n");  // a studio that stopped reading does not grow it forever
}

std::vector<nlohmann::json> StudioLink::takeCommands() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<nlohmann::json> out;
    out.swap(incoming_);
    return out;
}

std::string StudioLink::takeNotice() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string n;
    n.swap(notice_);
    return n;
}

void StudioLink::run() {
    std::unique_ptr<StudioSocket> socket;
    try {
        socket = std::make_unique<StudioSocket>(path_);
    } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        notice_ = "cannot reach the studio at " + path_ + " (" + e.what() + "): the session runs without it";
        return;
    }
    connected_ = true;
    std::string received, pending;
    while (!stop_) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            while (!outgoing_.empty() && pending.size() < 65536) {
                pending += outgoing_.front();
                outgoing_.pop_front();
            }
        }
        if (!socket->exchange(pending, received, 20)) break;
        for (std::size_t end; (end = received.find('\n')) != std::string::npos;) {
            const nlohmann::json command = nlohmann::json::parse(received.substr(0, end), nullptr, /*allow_exceptions=*/false);
            received.erase(0, end + 1);
            if (command.is_object()) {
                std::lock_guard<std::mutex> lock(mutex_);
                incoming_.push_back(command);
            }
        }
        if (received.size() > 1 << 20) received.clear();  // no line that long is a command
    }
    const bool was_stopping = stop_;
    connected_ = false;
    socket.reset();
    if (!was_stopping) {
        std::lock_guard<std::mutex> lock(mutex_);
        notice_ = "the studio went away: the session goes on without it";
    }
}

}  // namespace mrc::xr
