#include "session_log.h"

#include <stdexcept>

namespace mrc::xr {

SessionLog::SessionLog(const std::filesystem::path& path) : start_(std::chrono::steady_clock::now()) {
    if (path.empty()) return;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    out_.open(path, std::ios::app);
    if (!out_) throw std::runtime_error(path.string() + ": cannot open the session log for writing");
    enabled_ = true;
    writer_ = std::thread([this] { run(); });
}

SessionLog::~SessionLog() {
    if (!enabled_) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_one();
    writer_.join();
}

void SessionLog::write(nlohmann::json line) {
    if (!enabled_ && !tee_) return;
    line["t_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::string text = line.dump();
    if (tee_) tee_(text);
    if (!enabled_) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        queue_.push_back(std::move(text));
    }
    wake_.notify_one();
}

void SessionLog::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        while (!queue_.empty()) {
            std::string line = std::move(queue_.front());
            queue_.pop_front();
            lock.unlock();
            out_ << line << '\n';
            out_.flush();
            lock.lock();
        }
        if (stopping_) return;
    }
}

}  // namespace mrc::xr
