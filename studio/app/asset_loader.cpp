#include "app/asset_loader.h"

#include "scene/asset_facts.h"
#include "mrc/inspect/asset_info.h"
#include "mrc/util/error.h"

#include <QCoreApplication>
#include <QMetaObject>
#include <QPointer>
#include <QThreadPool>

namespace mrc::studio {

AssetLoader::AssetLoader(QObject* parent) : QObject(parent) {}

AssetLoader::~AssetLoader() {
    if (cancelled_) *cancelled_ = true;  // a running worker posts nothing more
}

void AssetLoader::start(const QStringList& paths) {
    QList<Request> requests;
    for (const QString& path : paths) requests.push_back({path, {}});
    start(requests);
}

void AssetLoader::start(const QList<Request>& requests) {
    if (busy_ || requests.isEmpty()) return;
    busy_ = true;
    cancelled_ = std::make_shared<std::atomic<bool>>(false);
    const auto cancelled = cancelled_;
    const QPointer<AssetLoader> self(this);
    QThreadPool::globalInstance()->start([requests, cancelled, self] {
        // Results travel to the GUI thread as queued calls on the application object (it outlives
        // every window); there each checks that the loader lives and the batch was not cancelled.
        auto post = [&](auto&& function) {
            QMetaObject::invokeMethod(
                qApp, [self, cancelled, function] { if (self && !*cancelled) function(*self); }, Qt::QueuedConnection);
        };
        int done = 0;
        for (const Request& request : requests) {
            if (*cancelled) break;
            const QString& path = request.path;
            try {
                io::LoadOptions options;
                options.options = request.options;
                auto result = std::make_shared<io::LoadResult>(io::loadIntoWorld(path.toStdString(), options));
                const QString description = AssetFacts::text(inspect::describe(path.toStdString(), *result));
                post([path, result, description](AssetLoader& loader) { emit loader.loaded(path, result, description); });
            } catch (const Error& e) {
                post([path, message = QString::fromStdString(e.what())](AssetLoader& loader) { emit loader.failed(path, message); });
            } catch (const std::bad_alloc&) {
                post([path](AssetLoader& loader) { emit loader.failed(path, tr("%1: out of memory").arg(path)); });
            }
            ++done;
            post([done, total = static_cast<int>(requests.size())](AssetLoader& loader) { emit loader.progress(done, total); });
        }
        QMetaObject::invokeMethod(
                qApp, [self, cancelled] {
                    if (!self || *cancelled) return;  // cancel() already reported the end
                    self->busy_ = false;
                    emit self->finished(false);
                },
                Qt::QueuedConnection);
    });
}

void AssetLoader::cancel() {
    if (!busy_) return;
    *cancelled_ = true;
    busy_ = false;
    emit finished(true);
}

}  // namespace mrc::studio
