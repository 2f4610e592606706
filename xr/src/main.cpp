// mrcompare-xr: the headset mode. This version reports what the OpenXR loader and runtime offer;
// the comparison session arrives with the headset issue.
#include "runtime_probe.h"

#include "mrc/version.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"MR-Compare headset mode (OpenXR)", "mrcompare-xr"};
    app.set_version_flag("--version", std::string("mrcompare-xr ") + mrc::kVersion);
    bool json = false, require_headset = false;
    app.add_flag("--json", json, "Report as JSON");
    app.add_flag("--require-headset", require_headset, "Exit with status 1 unless a runtime and a headset are available");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::CallForVersion& e) {
        std::cout << e.what() << "\n";
        return 0;
    } catch (const CLI::ParseError& e) {  // a wrong command line: exit 2, as mrcompare and the README say
        std::cerr << "mrcompare-xr: error: " << e.what() << " (see mrcompare-xr --help)\n";
        return 2;
    }

    const mrc::xr::RuntimeProbe probe = mrc::xr::probeRuntime();
    if (json) std::cout << mrc::xr::toJson(probe).dump(2) << "\n";
    else std::cout << mrc::xr::toText(probe);
    return require_headset && !(probe.runtime_available && probe.hmd_available) ? 1 : 0;
}
