// Prints an HTML page (as core's report writes it, with its pictures beside it) to PDF through
// Qt's rich-text printing: A4, the page's own page breaks. Needs a QGuiApplication (the offscreen
// platform will do).
#pragma once

#include <QString>

namespace mrc::studio {

// Returns an empty string on success, else what went wrong (naming the file).
QString htmlToPdf(const QString& html_path, const QString& pdf_path);

}  // namespace mrc::studio
