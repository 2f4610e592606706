// The studio link's byte stream to the studio's QLocalServer: a Unix domain socket on Linux and
// a named pipe (\\.\pipe\NAME) on Windows, which is what QLocalServer listens on there. Used from
// the link's own thread only (studio_link.h).
#pragma once

#include <string>

namespace mrc::xr {

class StudioSocket {
  public:
    // Connects to the server's full name (QLocalServer::fullServerName()); throws
    // std::runtime_error with the reason.
    explicit StudioSocket(const std::string& name);
    ~StudioSocket();
    StudioSocket(const StudioSocket&) = delete;
    StudioSocket& operator=(const StudioSocket&) = delete;
    // Sends what it can of `out` (erasing what went) and appends what arrived to `in`, waiting up
    // to wait_ms for either. False once the studio closed its end or the connection failed.
    bool exchange(std::string& out, std::string& in, int wait_ms);

  private:
#ifdef _WIN32
    void* pipe_ = nullptr;  // HANDLE
#else
    int fd_ = -1;
#endif
};

}  // namespace mrc::xr
