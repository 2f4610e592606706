#include "studio_link.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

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
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    if (fd < 0 || path_.size() >= sizeof address.sun_path) {
        std::lock_guard<std::mutex> lock(mutex_);
        notice_ = "cannot reach the studio at " + path_ + ": the session runs without it";
        if (fd >= 0) ::close(fd);
        return;
    }
    std::memcpy(address.sun_path, path_.c_str(), path_.size() + 1);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
        std::lock_guard<std::mutex> lock(mutex_);
        notice_ = "cannot reach the studio at " + path_ + " (" + std::strerror(errno) + "): the session runs without it";
        ::close(fd);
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
        pollfd p{fd, static_cast<short>(POLLIN | (pending.empty() ? 0 : POLLOUT)), 0};
        if (::poll(&p, 1, 20) < 0 && errno != EINTR) break;
        if (p.revents & (POLLERR | POLLHUP | POLLNVAL)) break;
        if (p.revents & POLLOUT) {
            const ssize_t n = ::send(fd, pending.data(), pending.size(), MSG_NOSIGNAL);
            if (n < 0 && errno != EAGAIN && errno != EINTR) break;
            if (n > 0) pending.erase(0, static_cast<std::size_t>(n));
        }
        if (p.revents & POLLIN) {
            char buffer[4096];
            const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
            if (n <= 0) break;  // the studio closed its end
            received.append(buffer, static_cast<std::size_t>(n));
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
    }
    const bool was_stopping = stop_;
    connected_ = false;
    ::close(fd);
    if (!was_stopping) {
        std::lock_guard<std::mutex> lock(mutex_);
        notice_ = "the studio went away: the session goes on without it";
    }
}

}  // namespace mrc::xr
