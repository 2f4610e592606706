// The study window (Study > Study and experimenter console): the open study file, its plan
// (PlanEditor) and the experimenter's console (ExperimenterConsole) in two tabs, and the export
// to CSV. A window of its own, so it can sit on a second screen beside the main one.
#pragma once

#include "mrc/study/database.h"

#include <QWidget>

#include <memory>

class QLabel;
class QPushButton;
class QTabWidget;
class QThread;

namespace mrc::studio {

class ExperimenterConsole;
class HeadsetLauncher;
class PlanEditor;

class StudyWindow : public QWidget {
    Q_OBJECT
public:
    StudyWindow(HeadsetLauncher* headset, QWidget* parent = nullptr);
    ~StudyWindow() override;

    bool openStudy(const QString& path);    // false with the reason said
    bool createStudy(const QString& path);  // from the plan editor's fields
    bool applyPlan();                       // the plan editor's fields onto the open study
    bool exportCsv(const QString& folder);
    // The study report (mrcompare study report): the analysis and the HTML page run on a worker
    // with its own connection to the study, then the PDF is printed here; `pdf_path`'s page and
    // figures go beside it (NAME.html, NAME_files/). False when no study is open or one is being
    // written; reportFinished says how it ended.
    bool startReport(const QString& pdf_path);
    bool writingReport() const { return report_thread_ != nullptr; }
    void setCurrentProject(const QString& project_path, const QStringList& reconstruction_files);

    study::StudyDatabase* study() const { return study_.get(); }
    PlanEditor* planEditor() const { return plan_; }
    ExperimenterConsole* console() const { return console_; }
    QTabWidget* tabs() const { return tabs_; }
    QString lastMessage() const { return last_message_; }

signals:
    void reportFinished(bool written);

protected:
    void changeEvent(QEvent* event) override;

private:
    void say(const QString& text);
    void retranslate();
    std::unique_ptr<study::StudyDatabase> study_;
    HeadsetLauncher* headset_;
    QTabWidget* tabs_ = nullptr;
    PlanEditor* plan_ = nullptr;
    ExperimenterConsole* console_ = nullptr;
    QLabel *file_ = nullptr, *message_ = nullptr;
    QPushButton *open_ = nullptr, *export_ = nullptr, *report_ = nullptr;
    QThread* report_thread_ = nullptr;
    QString last_message_;
};

}  // namespace mrc::studio
