// The `mrcompare` command line, callable in-process (tests drive it this way).
#pragma once

#include <ostream>

namespace mrc::cli {

// Runs the command line. Exit codes: 0 success, 1 the work failed (bad file, failed run), 2 the
// command line itself is wrong. Errors are one line on `err`, naming the file and place.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace mrc::cli
