// How subcommands plug into the CLI: each file in commands/ adds one subcommand to the app and
// sets the action to run after parsing.
#pragma once

#include "mrc/model/transform.h"
#include "mrc/registration/estimates.h"
#include "mrc/document/registration_document.h"
#include "mrc/util/text_file.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace mrc::cli {

struct Context {
    std::ostream& out;
    std::ostream& err;
    bool json = false;
    std::function<int()> action;  // set by the chosen subcommand's callback
};

void addInfoCommand(CLI::App& app, Context& context);
void addDemoCommand(CLI::App& app, Context& context);
void addPluginsCommand(CLI::App& app, Context& context);
void addConvertCommand(CLI::App& app, Context& context);
void addRegisterCommand(CLI::App& app, Context& context);
void addScanSimCommand(CLI::App& app, Context& context);
void addBenchCommand(CLI::App& app, Context& context);
void addRenderCommand(CLI::App& app, Context& context);
void addReportCommand(CLI::App& app, Context& context);
void addStudyCommand(CLI::App& app, Context& context);
void addStudyFitCommand(CLI::App& study, Context& context);  // study_fit.cpp
void addStudyReportCommands(CLI::App& study, Context& context);  // study_report.cpp: simulate, analyse, report
void addExportCommand(CLI::App& app, Context& context);
void addEvalCommand(CLI::App& app, Context& context);        // eval.cpp: eval markers, aruco, visual
void addEvalRenderCommand(CLI::App& eval, Context& context);  // eval_render.cpp
void addEvalViewpointsCommand(CLI::App& eval, Context& context);  // eval_viewpoints.cpp

// The whole of a small text file given on the command line (a transform, a camera, a run's JSON);
// throws FileError when it cannot be opened.
using mrc::readTextFile;  // mrc/util/text_file.h

// Transforms from files: document::readTransformFile (mrc/document/registration_document.h).
using mrc::document::readTransformFile;

// The verdict as the summary line's first word: VALID, DOUBTFUL or INVALID.
inline std::string verdictWord(const Validity& validity) {
    std::string word = verdictStatus(validity);
    for (char& c : word) c = static_cast<char>(c - 'a' + 'A');
    return word;
}

// "mrcompare: error: <message>"; returns 1 for use as an exit code.
int reportError(Context& context, const std::string& message);

}  // namespace mrc::cli
