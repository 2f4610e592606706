// Runs the registration pipeline on a worker thread with per-stage progress and cancel, then the
// residual map of the result; the GUI thread gets the finished run.
#pragma once

#include "registration/registration_run.h"

#include "mrc/model/scene.h"

#include <QObject>

#include <atomic>
#include <memory>

namespace mrc::studio {

class RegistrationRunner : public QObject {
    Q_OBJECT
public:
    explicit RegistrationRunner(QObject* parent = nullptr);
    ~RegistrationRunner() override;

    // `run` carries the ids, paths, params and initial pose; ignored while busy.
    void start(RegistrationRun run, std::shared_ptr<const AssetData> source, std::shared_ptr<const AssetData> target);
    void cancel();  // the pipeline stops at its next check and reports "cancelled"
    bool busy() const { return busy_; }

signals:
    void stageChanged(const QString& stage, double fraction);
    void finished(std::shared_ptr<mrc::studio::RegistrationRun> run);  // valid or not, cancelled too
    void failed(const QString& message);

private:
    std::shared_ptr<std::atomic<bool>> cancelled_;
    bool busy_ = false;
};

}  // namespace mrc::studio
