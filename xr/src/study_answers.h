// The questionnaire panel's database work, off the frame loop: saving an answer (a transaction
// that syncs to disk, and that waits up to the database's busy timeout while the experimenter's
// console holds the study) and reading the current answers back. One request at a time runs on a
// worker thread; the frame loop starts one, goes on drawing, and collects the outcome when it is
// there. Free of OpenXR, so it is tested on its own.
#pragma once

#include "questionnaire_panel.h"
#include "study_session.h"

#include <future>
#include <optional>
#include <string>

namespace mrc::xr {

class StudyAnswers {
  public:
    explicit StudyAnswers(StudySession& study) : study_(study) {}
    ~StudyAnswers();  // waits for the request in flight: a save that started is finished

    struct Outcome {
        enum Kind { Saved, NotSaved, Answers, NotRead } kind = NotRead;
        QuestionnairePanel::Action answer;      // Saved, NotSaved: what was asked to be saved
        study::Answer saved;                    // Saved: as stored (its id, what it replaces)
        QuestionnairePanel::AnswerMap answers;  // Answers: the participant's current answers here
        std::string error;                      // NotSaved, NotRead
    };

    bool busy() const { return pending_.valid(); }
    // Both require !busy(): the panel holds further clicks until the outcome is collected.
    void save(const QuestionnairePanel::Action& answer);
    void read();
    // The outcome of the request in flight, once, when it has finished; never waits.
    std::optional<Outcome> poll();
    // Waits for the request in flight (the session is ending) and returns its outcome.
    std::optional<Outcome> finish();

  private:
    StudySession& study_;
    std::future<Outcome> pending_;
};

}  // namespace mrc::xr
