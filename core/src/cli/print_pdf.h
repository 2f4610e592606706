// Reports' PDFs: Qt's printing of the HTML page, done by mrcompare-pdf next to this program
// (built with the studio), on Qt's offscreen platform so that no display is needed.
#pragma once

#include <string>

namespace mrc::cli {

// Throws Error when mrcompare-pdf is missing, FileError naming `pdf` when it fails.
void printToPdf(const std::string& html, const std::string& pdf);

}  // namespace mrc::cli
