// A participant's session of a study in one room (mrcompare-xr --study S --participant P --room R):
// the room's project shown with its conditions in the participant's order (as letters, never
// method names), the session recorded in the study, and the headset panel's answers stored in
// the study database (device "headset"), each in its own transaction.
#pragma once

#include "content.h"
#include "questionnaire_panel.h"

#include "mrc/study/database.h"

#include <memory>
#include <string>
#include <vector>

namespace mrc::xr {

class StudySession {
public:
    // Throws mrc::Error naming the study, participant or room that is wrong.
    StudySession(const std::string& study_path, std::string participant, std::string room);

    // The room's project, its reconstructions ordered as the participant sees them; throws when a
    // condition's asset is not among what the project shows.
    Content loadContent() const;
    std::string scanFile() const;  // the room's scan (the simulator's real world)
    const std::vector<std::string>& conditions() const { return conditions_; }  // presentation order
    const std::string& participant() const { return participant_; }
    const std::string& room() const { return room_; }
    // Where the session log goes unless --log says: <study>-logs/<participant>-<room>-<UTC>.jsonl.
    std::string defaultLogPath() const;

    void begin(const std::string& log_path);
    void end(const std::string& reason);

    // The panel's pages: the per-room questionnaires, after the per-reconstruction ones when the
    // plan lets the headset ask those too.
    std::vector<PanelPage> panelPages() const;
    QuestionnairePanel::AnswerMap currentAnswers();
    study::Answer record(const QuestionnairePanel::Action& answer);  // throws ParameterError / FileError

private:
    std::string path_, participant_, room_;
    std::unique_ptr<study::StudyDatabase> db_;
    std::vector<std::string> conditions_;
    std::vector<study::Questionnaire> questionnaires_;  // as the session began: the panel's pages point into them
    std::int64_t session_ = 0;
};

}  // namespace mrc::xr
