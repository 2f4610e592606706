// mrcompare-pdf HTML PDF: prints a report page to PDF (used by `mrcompare report --pdf`).
#include "report/html_to_pdf.h"

#include <QGuiApplication>

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: mrcompare-pdf REPORT.html OUT.pdf\n");
        return 2;
    }
    QGuiApplication app(argc, argv);
    const QString error = mrc::studio::htmlToPdf(QString::fromLocal8Bit(argv[1]), QString::fromLocal8Bit(argv[2]));
    if (!error.isEmpty()) {
        std::fprintf(stderr, "mrcompare-pdf: error: %s\n", qPrintable(error));
        return 1;
    }
    return 0;
}
