// Pieces of the reports' HTML pages, in the subset of HTML 4 and CSS that Qt's rich text prints
// (mrcompare-pdf): escaping, fixed-point numbers, captioned pictures from the page's folder.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace mrc::report::html {

inline std::string escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

inline std::string fixed(double v, int digits) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

// A picture from the page's folder (NAME_files/FILE), centred, `width_px` wide, with its caption.
inline std::string picture(const std::string& folder_name, const std::string& file, const std::string& caption, int width_px) {
    return "<p align=\"center\"><img src=\"" + escape(folder_name + "/" + file) + "\" width=\"" + std::to_string(width_px) + "\"><br><i>" +
           escape(caption) + "</i></p>\n";
}

}  // namespace mrc::report::html
