#include "registration/registration_runner.h"

#include "mrc/document/export_files.h"
#include "mrc/util/error.h"

#include <QCoreApplication>
#include <QMetaObject>
#include <QPointer>
#include <QThreadPool>

namespace mrc::studio {

QString RegistrationRun::methodText() const {
    // What ran (a retry may change the coarse stage, auto the fine one for sparse points), once it has.
    const registration::PipelineParams& params = registration::parametersUsed(result, this->params);
    const char* coarse = "none";
    switch (params.coarse) {
        case registration::CoarseMethod::TlsClique: coarse = "TLS-clique"; break;
        case registration::CoarseMethod::TurboClique: coarse = "TurboClique"; break;
        case registration::CoarseMethod::Ransac: coarse = "RANSAC"; break;
        case registration::CoarseMethod::Fgr: coarse = "FGR"; break;
        case registration::CoarseMethod::None: coarse = "—"; break;
    }
    const char* fine = "—";
    if (params.fine_enabled) switch (params.fine.method) {
            case registration::FineMethod::Vgicp: fine = "VGICP"; break;
            case registration::FineMethod::Gicp: fine = "GICP"; break;
            case registration::FineMethod::IcpPointToPoint: fine = "ICP"; break;
            case registration::FineMethod::IcpPointToPlane: fine = "ICP (plane)"; break;
        }
    return QStringLiteral("%1 + %2").arg(QString::fromUtf8(coarse), QString::fromUtf8(fine));
}

void computeRunResiduals(RegistrationRun& run, const AssetData& source, const PointCloud& target, registration::ResidualMode mode) {
    registration::ResidualParams params = document::exportResidualParams();  // what an export summarises
    params.mode = mode;
    run.residuals = registration::computeResiduals(positionsOf(source), run.result.transform, target, params);
    run.residual_mode = mode;
}

RegistrationRunner::RegistrationRunner(QObject* parent) : QObject(parent) {}

RegistrationRunner::~RegistrationRunner() {
    if (cancelled_) *cancelled_ = true;  // a running worker stops soon and posts nothing
}

void RegistrationRunner::start(RegistrationRun run, std::shared_ptr<const AssetData> source, std::shared_ptr<const AssetData> target) {
    if (busy_) return;
    busy_ = true;
    cancelled_ = std::make_shared<std::atomic<bool>>(false);
    const auto cancelled = cancelled_;
    const QPointer<RegistrationRunner> self(this);
    auto job = std::make_shared<RegistrationRun>(std::move(run));
    QThreadPool::globalInstance()->start([job, source, target, cancelled, self] {
        auto post = [&](auto&& function) {
            QMetaObject::invokeMethod(qApp, [self, function] { if (self) function(*self); }, Qt::QueuedConnection);
        };
        try {
            const PointCloud target_points = asPointCloud(*target);
            job->result = registration::registerAssets(
                *source, target_points, job->params, job->initial, [&](const std::string& stage, double fraction) {
                    if (*cancelled) return false;
                    post([stage = QString::fromStdString(stage), fraction](RegistrationRunner& r) { emit r.stageChanged(stage, fraction); });
                    return true;
                });
            if (!*cancelled && !target_points.empty()) {
                post([](RegistrationRunner& r) { emit r.stageChanged(QStringLiteral("residuals"), 0.0); });
                computeRunResiduals(*job, *source, target_points, registration::ResidualMode::NearestPoint);
            }
            post([job](RegistrationRunner& r) {
                r.busy_ = false;
                emit r.finished(job);
            });
        } catch (const std::exception& e) {  // mrc::Error from bad parameters, bad_alloc on huge inputs
            post([message = QString::fromStdString(e.what())](RegistrationRunner& r) {
                r.busy_ = false;
                emit r.failed(message);
            });
        }
    });
}

void RegistrationRunner::cancel() {
    if (cancelled_) *cancelled_ = true;
}

}  // namespace mrc::studio
