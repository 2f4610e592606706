#include "print_pdf.h"

#include "mrc/util/error.h"

#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace mrc::cli {

namespace fs = std::filesystem;

namespace {

fs::path executableFolder() {
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    return error ? fs::path() : self.parent_path();
}

}  // namespace

void printToPdf(const std::string& html, const std::string& pdf) {
    const fs::path tool = executableFolder() / "mrcompare-pdf";
    if (!fs::exists(tool))
        throw Error("PDF output needs mrcompare-pdf next to mrcompare (" + tool.string() + "), which is built with the studio (Qt 6)");
    std::vector<std::string> env_strings;
    for (char** e = environ; *e; ++e)
        if (std::string(*e).rfind("QT_QPA_PLATFORM=", 0) != 0) env_strings.emplace_back(*e);
    env_strings.emplace_back("QT_QPA_PLATFORM=offscreen");
    std::vector<char*> envp;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::string program = tool.string(), in = html, out = pdf;
    char* argv[] = {program.data(), in.data(), out.data(), nullptr};
    pid_t pid = 0;
    if (posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv, envp.data()) != 0) throw Error("cannot start " + program);
    int status = 0;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw FileError(pdf, "mrcompare-pdf could not print the report");
}

}  // namespace mrc::cli
