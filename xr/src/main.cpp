// mrcompare-xr: the headset mode. Reports what the OpenXR loader and runtime offer; shows a
// project's (or files') registered reconstructions over the room with the 3D Slider; runs a
// participant's study session in a room (--study); with --simulator, in our headset simulator.
#include "content.h"
#include "headset_program.h"
#include "runtime_probe.h"
#include "study_session.h"

#include "mrc/version.h"

#include <CLI/CLI.hpp>
#include <QGuiApplication>
#include <QLocale>

#include <csignal>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>

namespace {

// The simulator's manifest for a profile, beside this program: ../lib[/<multiarch>]/ in the build
// and install trees.
std::filesystem::path simulatorManifest(const std::string& profile) {
#ifdef _WIN32
    (void)profile;
    return {};  // the simulator is a Linux runtime (GLX and EGL windows); on Windows use Quest Link
#else
    const std::string name =
        profile == "quest-link" ? "mrcompare_openxr_simulator.json" : "mrcompare_openxr_simulator-" + profile + ".json";
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    for (const char* lib : {"lib", "lib/x86_64-linux-gnu", "lib64"}) {
        const auto candidate = exe.parent_path().parent_path() / lib / name;
        if (std::filesystem::exists(candidate)) return candidate;
    }
    return {};
#endif
}

void setEnvironment(const char* name, const std::string& value) {
#ifdef _WIN32
    _putenv_s(name, value.c_str());
#else
    setenv(name, value.c_str(), 1);
#endif
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"MR-Compare headset mode (OpenXR)", "mrcompare-xr"};
    app.set_version_flag("--version", std::string("mrcompare-xr ") + mrc::kVersion);
    bool json = false, require_headset = false, simulator = false, preview = false;
    std::string profile = "quest-link", world, transform, scan, log;
    std::vector<std::string> reconstructions;
    std::string project;
    app.add_flag("--json", json, "Report as JSON");
    app.add_flag("--require-headset", require_headset, "Exit with status 1 unless a runtime and a headset are available");
    app.add_flag("--simulator", simulator,
                 "Run in MR-Compare's headset simulator (a desktop window; keys and mouse are the head and controllers) "
                 "instead of the active OpenXR runtime; implies --preview");
    app.add_option("--profile", profile, "The runtime the simulator behaves like")
        ->check(CLI::IsMember({"quest-link", "wivrn", "vr-only"}))
        ->default_str("quest-link");
    app.add_option("--world", world, "The room the simulator's passthrough shows: a mesh, point cloud or 3DGS file "
                                     "(default: a built-in room)")
        ->check(CLI::ExistingFile);
    app.add_flag("--preview", preview, "Start a session that shows the room through passthrough, until the runtime ends it");
    app.add_option("project", project, "A studio project (.mrcproj): its registered reconstructions over the room, "
                                       "the target of its registration as the scan")
        ->check(CLI::ExistingFile);
    app.add_option("--reconstruction", reconstructions, "Reconstructions to compare with the room (3DGS, mesh or point cloud); "
                                                         "A and B on the right controller step through them")
        ->check(CLI::ExistingFile);
    app.add_option("--transform", transform, "Where the reconstructions go in the scan's frame: a registration result, "
                                             "the studio's anchored export, its Unity JSON or a 4x4 text matrix")
        ->check(CLI::ExistingFile);
    app.add_option("--scan", scan, "The scan of the room (shown in its place where the runtime has no passthrough)")->check(CLI::ExistingFile);
    app.add_option("--log", log, "Write the session log (JSON Lines: poses at 10 Hz, switches, problems) here");
    bool create_anchor = false;
    std::string studio_socket;
    app.add_option("--studio-socket", studio_socket, "The studio's local socket (set by the studio's Open in headset)");
    std::string study, participant, room, language;
    app.add_option("--study", study, "A study (.mrcstudy): show ROOM's reconstructions in PARTICIPANT's order, as letters, "
                                     "with the questionnaire panel (left menu button); answers go into the study")
        ->check(CLI::ExistingFile);
    app.add_option("--participant", participant, "With --study: the participant's id");
    app.add_option("--room", room, "With --study: the room");
    app.add_option("--language", language, "The questionnaire panel's language: en, de or zh_CN (default: the system's)");
    std::string viewpoints;
    double viewpoint_hold_s = 3.0;
    app.add_option("--viewpoints", viewpoints, "Add the evaluation viewpoints (right grip, or the studio) to this file "
                                               "(default: LOG-viewpoints.json beside the log, else viewpoints.json here)");
    app.add_option("--viewpoint-hold", viewpoint_hold_s, "Seconds of passthrough alone after a viewpoint, for the headset's screenshot")
        ->check(CLI::Range(0.5, 60.0))
        ->capture_default_str();
    app.add_flag("--create-anchor", create_anchor, "Make and save a spatial anchor at the scan's origin and print its UUID "
                                                   "(anchor the studio's export to it to find the room in later sessions)");
    try {
        app.parse(argc, argv);
        if ((app.count("--profile") || app.count("--world")) && !simulator)
            throw CLI::ValidationError("--profile and --world", "need --simulator");
        if ((!transform.empty() || !scan.empty()) && reconstructions.empty())
            throw CLI::ValidationError("--transform and --scan", "need --reconstruction");
        if (!project.empty() && !reconstructions.empty())
            throw CLI::ValidationError("a project", "brings its reconstructions: give it or --reconstruction, not both");
        if (!study.empty() && (participant.empty() || room.empty())) throw CLI::ValidationError("--study", "needs --participant and --room");
        if (study.empty() && (!participant.empty() || !room.empty())) throw CLI::ValidationError("--participant and --room", "need --study");
        if (!study.empty() && (!project.empty() || !reconstructions.empty()))
            throw CLI::ValidationError("--study", "brings the room's project: give no project or --reconstruction with it");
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

    // The study is opened once: the simulator takes its room's scan as the world, the session its content.
    std::shared_ptr<mrc::xr::StudySession> study_session;
    std::exception_ptr study_problem;  // said where the session is made, after the runtime report
    if (!study.empty()) {
        try {
            study_session = std::make_shared<mrc::xr::StudySession>(study, participant, room);
        } catch (...) {
            study_problem = std::current_exception();
        }
    }
    if (simulator) {
        const auto manifest = simulatorManifest(profile);
        if (manifest.empty()) {
            std::cerr << "mrcompare-xr: the headset simulator is not installed beside this program (no "
                         "lib/mrcompare_openxr_simulator*.json next to its folder)\n";
            return 1;
        }
        setEnvironment("XR_RUNTIME_JSON", manifest.string());
        setEnvironment("MRC_XR_SIM_PROFILE", profile);
        // A study room's real world is its scan, unless --world says otherwise.
        if (world.empty() && study_session) {
            try {
                world = study_session->scanFile();
            } catch (const std::exception&) {
                // a project that cannot be read is said below, where its content is loaded
            }
        }
        if (!world.empty()) setEnvironment("MRC_XR_SIM_WORLD", std::filesystem::absolute(world).string());
        preview = reconstructions.empty() && project.empty() && study.empty();
    }

    const mrc::xr::RuntimeProbe probe = mrc::xr::probeRuntime();
    if (json) std::cout << mrc::xr::toJson(probe).dump(2) << "\n";
    else std::cout << mrc::xr::toText(probe);
    if (require_headset && !(probe.runtime_available && probe.hmd_available)) return 1;
    const bool comparison = !reconstructions.empty() || !project.empty() || !study.empty();
    if (!preview && !comparison) return 0;
    if (!probe.runtime_available) {
        std::cerr << "mrcompare-xr: no OpenXR runtime is active. Runtimes that work: Meta Quest Link (Windows, with its "
                     "developer passthrough settings on), WiVRn or Monado (Linux), SteamVR (no passthrough); or try "
                     "mrcompare-xr --simulator\n";
        return 1;
    }
    if (comparison) {
        // The studio's Stop and Ctrl+C end the session as leaving it in the headset would.
        std::signal(SIGTERM, [](int) { mrc::xr::requestHeadsetStop(); });
        std::signal(SIGINT, [](int) { mrc::xr::requestHeadsetStop(); });
        mrc::xr::HeadsetOptions options;
        // The questionnaire panel's QPainter needs a QGuiApplication: on the offscreen platform, so
        // Qt opens no window and touches no display (the GL context is GLX's, below).
        std::unique_ptr<QGuiApplication> gui;
        try {
            if (!study.empty()) {
                qputenv("QT_QPA_PLATFORM", "offscreen");
                static int qt_argc = 1;
                static char* qt_argv[] = {argv[0], nullptr};
                gui = std::make_unique<QGuiApplication>(qt_argc, qt_argv);
                if (study_problem) std::rethrow_exception(study_problem);
                options.study = study_session;
                options.content = options.study->loadContent();
                options.language = language.empty() ? QLocale::system().name().toStdString() : language;
                if (log.empty()) {
                    log = options.study->defaultLogPath();
                    std::filesystem::create_directories(std::filesystem::path(log).parent_path());
                }
            } else {
                options.content = project.empty() ? mrc::xr::loadContent(reconstructions, transform, scan) : mrc::xr::loadProjectContent(project);
            }
        } catch (const std::exception& e) {
            std::cerr << "mrcompare-xr: " << e.what() << "\n";
            return 1;
        }
        options.log = log;
        options.viewpoints_file = viewpoints;
        options.viewpoint_hold_s = viewpoint_hold_s;
        options.create_anchor = create_anchor;
        options.studio_socket = studio_socket;
        const mrc::xr::HeadsetResult result = mrc::xr::runHeadsetSession(std::move(options));
        std::cout << "Session ended: " << result.ended << " (" << result.frames << " frames, " << result.composition << ")\n";
        return result.ok ? 0 : 1;
    }
    std::cout << "Passthrough preview: leave from the headset's menu (in the simulator: Esc or close its window).\n" << std::flush;
    std::signal(SIGTERM, [](int) { mrc::xr::requestHeadsetStop(); });
    std::signal(SIGINT, [](int) { mrc::xr::requestHeadsetStop(); });
    mrc::xr::HeadsetOptions options;
    options.preview = true;
    options.log = log;
    options.viewpoints_file = viewpoints;
    options.viewpoint_hold_s = viewpoint_hold_s;
    const mrc::xr::HeadsetResult result = mrc::xr::runHeadsetSession(std::move(options));
    std::cout << "Passthrough by " << (result.composition.empty() ? "?" : result.composition) << ", " << result.frames << " frames\n";
    if (!result.ok) {
        std::cerr << "mrcompare-xr: the session ended early: " << result.ended << "\n";
        return 1;
    }
    return 0;
}
