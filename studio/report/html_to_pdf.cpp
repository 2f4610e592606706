#include "report/html_to_pdf.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>

namespace mrc::studio {

QString htmlToPdf(const QString& html_path, const QString& pdf_path) {
    QFile html(html_path);
    if (!html.open(QIODevice::ReadOnly)) return QStringLiteral("%1: cannot open").arg(html_path);
    const QString text = QString::fromUtf8(html.readAll());
    QTextDocument document;
    // The pictures, by the relative names the page uses: rich text does not read files itself.
    const QDir folder = QFileInfo(html_path).absoluteDir();
    QDirIterator pictures(folder.absoluteFilePath(QFileInfo(html_path).completeBaseName() + "_files"), {"*.png"}, QDir::Files);
    while (pictures.hasNext()) {
        const QString file = pictures.next();
        QImage image(file);
        if (image.isNull()) return QStringLiteral("%1: not a readable picture").arg(file);
        document.addResource(QTextDocument::ImageResource, QUrl(folder.relativeFilePath(file)), image);
    }
    document.setHtml(text);
    // Written to a temporary file and renamed: a failed print leaves no half PDF.
    const QString temporary = pdf_path + ".part";
    {
        QPdfWriter writer(temporary);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
        writer.setResolution(150);
        const QString title = document.metaInformation(QTextDocument::DocumentTitle);  // the page's <title>
        writer.setTitle(title.isEmpty() ? QStringLiteral("Report") : title);
        writer.setCreator(QStringLiteral("MR-Compare Studio"));
        document.setPageSize(QSizeF(writer.width(), writer.height()));
        document.print(&writer);
    }
    if (!QFileInfo(temporary).exists() || QFileInfo(temporary).size() == 0) {
        QFile::remove(temporary);
        return QStringLiteral("%1: cannot write the PDF").arg(pdf_path);
    }
    QFile::remove(pdf_path);
    if (!QFile::rename(temporary, pdf_path)) {
        QFile::remove(temporary);
        return QStringLiteral("%1: cannot write the PDF").arg(pdf_path);
    }
    return {};
}

}  // namespace mrc::studio
