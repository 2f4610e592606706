// Loads files through core on a worker thread, one after another, and hands each result to the GUI
// thread; cancel() drops whatever has not been handed over yet. Core's readers do not stop in the
// middle of a file, so a cancelled file finishes on the worker and is thrown away, while the
// window stays responsive throughout.
#pragma once

#include "mrc/io/world_import.h"

#include <QObject>
#include <QStringList>

#include <atomic>
#include <memory>

namespace mrc::studio {

class AssetLoader : public QObject {
    Q_OBJECT
public:
    explicit AssetLoader(QObject* parent = nullptr);
    ~AssetLoader() override;

    struct Request {
        QString path;
        plugin::ParameterValues options;  // the importer's
    };
    void start(const QStringList& paths);  // ignored while busy
    void start(const QList<Request>& requests);
    void cancel();
    bool busy() const { return busy_; }

signals:
    // `description` is AssetFacts::text of the file, made on the worker too (it scans every splat).
    void loaded(const QString& path, std::shared_ptr<mrc::io::LoadResult> result, const QString& description);
    void failed(const QString& path, const QString& message);
    void progress(int done, int total);
    void finished(bool cancelled);

private:
    std::shared_ptr<std::atomic<bool>> cancelled_;
    bool busy_ = false;
};

}  // namespace mrc::studio
