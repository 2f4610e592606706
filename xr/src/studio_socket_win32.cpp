// Compiled only on Windows; checked here with MinGW (xr.windows_sources_compile), never run.
#include "studio_socket.h"

#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX
#endif
#include <windows.h>

#include <stdexcept>
#include <thread>

namespace mrc::xr {

namespace {
std::string windowsError(DWORD code) { return "Windows error " + std::to_string(code); }
HANDLE handle(void* pipe) { return static_cast<HANDLE>(pipe); }
}  // namespace

StudioSocket::StudioSocket(const std::string& name) {
    // The studio's server may be busy accepting another client for a moment.
    for (int attempt = 0;; ++attempt) {
        HANDLE pipe =
            CreateFileA(name.c_str(), GENERIC_READ | GENERIC_WRITE, 0, nullptr, OPEN_EXISTING, 0, nullptr);
        if (pipe != INVALID_HANDLE_VALUE) {
            pipe_ = pipe;
            break;
        }
        const DWORD error = GetLastError();
        if (error != ERROR_PIPE_BUSY || attempt == 10) throw std::runtime_error(windowsError(error));
        WaitNamedPipeA(name.c_str(), 200);
    }
    // Non-blocking: a studio that stops reading must not hold the link's thread (and the headset
    // process's exit) in WriteFile once the pipe's buffer is full.
    DWORD mode = PIPE_READMODE_BYTE | PIPE_NOWAIT;
    SetNamedPipeHandleState(handle(pipe_), &mode, nullptr, nullptr);
}

StudioSocket::~StudioSocket() { CloseHandle(handle(pipe_)); }

bool StudioSocket::exchange(std::string& out, std::string& in, int wait_ms) {
    // A non-blocking byte-mode pipe: a write takes what fits in the pipe's buffer, a read only what
    // PeekNamedPipe says is there, so neither waits.
    if (!out.empty()) {
        DWORD written = 0;
        // A full buffer writes nothing and succeeds; failing means the pipe is closing (ERROR_NO_DATA).
        if (!WriteFile(handle(pipe_), out.data(), static_cast<DWORD>(out.size()), &written, nullptr))
            return false;
        out.erase(0, written);
    }
    DWORD available = 0;
    if (!PeekNamedPipe(handle(pipe_), nullptr, 0, nullptr, &available, nullptr))
        return false;  // the studio closed its end
    if (available == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
        return true;
    }
    char buffer[4096];
    DWORD read = 0;
    if (!ReadFile(handle(pipe_), buffer,
                  available < sizeof buffer ? available : static_cast<DWORD>(sizeof buffer), &read, nullptr))
        return false;
    in.append(buffer, read);
    return true;
}

}  // namespace mrc::xr
