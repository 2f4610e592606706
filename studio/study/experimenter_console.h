// The experimenter's console: run a study session with a participant. Choose the participant and
// the room (in their order), see the order (A = which method: the experimenter knows, the
// participant sees letters), start the headset session, see which reconstruction the headset
// shows right now and show another from here, open the questionnaire panel in the headset, and
// enter the answers said aloud into the grid, one questionnaire at a time, with what is still
// unanswered marked and the progress of the whole room. Answers the headset panel stores appear
// here within a second.
#pragma once

#include "mrc/study/database.h"

#include <QJsonObject>
#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QHBoxLayout;
class QTimer;

namespace mrc::studio {

class AnswerGrid;
class HeadsetLauncher;

class ExperimenterConsole : public QWidget {
    Q_OBJECT
public:
    ExperimenterConsole(HeadsetLauncher* headset, QWidget* parent = nullptr);
    ~ExperimenterConsole() override;

    void setStudy(study::StudyDatabase* study);  // nullptr: none open
    void selectParticipant(const QString& participant, const QString& room);
    void selectQuestionnaire(const QString& id);
    void refresh();  // re-reads the answers (the headset's too)

    AnswerGrid* grid() const { return grid_; }
    QString headsetShows() const;  // "B (mcmc)" or "" when no session runs
    int answered() const { return answered_; }
    int expected() const { return expected_; }
    void retranslate();

signals:
    void message(const QString& text);

private:
    void rebuildRooms();
    void rebuildConditionButtons();
    void updateHeadsetState();
    void headsetEvent(const QJsonObject& event);
    std::vector<std::string> conditions() const;  // the chosen room's, in the participant's order
    study::StudyDatabase* study_ = nullptr;
    HeadsetLauncher* headset_;
    QComboBox *participant_ = nullptr, *room_ = nullptr, *questionnaire_ = nullptr;
    QLabel *order_ = nullptr, *headset_state_ = nullptr, *shows_ = nullptr, *entry_ = nullptr, *participant_label_ = nullptr,
           *room_label_ = nullptr, *questionnaire_label_ = nullptr;
    QCheckBox* simulator_ = nullptr;
    QPushButton *start_ = nullptr, *panel_ = nullptr, *next_unanswered_ = nullptr;
    QHBoxLayout* show_buttons_ = nullptr;
    std::vector<QPushButton*> condition_buttons_;
    QProgressBar* progress_ = nullptr;
    AnswerGrid* grid_ = nullptr;
    QTimer* timer_ = nullptr;
    int shown_index_ = -1;
    bool session_is_ours_ = false;
    QString session_participant_, session_room_;
    int answered_ = 0, expected_ = 0;
    std::vector<study::Answer> last_answers_;
    const study::Questionnaire* shown_questionnaire_ = nullptr;
    QString shown_for_;  // the participant/room the grid shows
    QLabel* scale_ = nullptr;  // what the grid shows (changes when the plan is re-read)
};

}  // namespace mrc::studio
