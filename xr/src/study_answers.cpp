#include "study_answers.h"

#include <stdexcept>

namespace mrc::xr {

StudyAnswers::~StudyAnswers() {
    if (pending_.valid()) pending_.wait();
}

void StudyAnswers::save(const QuestionnairePanel::Action& answer) {
    if (busy()) throw std::logic_error("StudyAnswers::save while a request is in flight");
    pending_ = std::async(std::launch::async, [this, answer] {
        Outcome outcome;
        outcome.answer = answer;
        try {
            outcome.saved = study_.record(answer);  // on disk when it returns
            outcome.kind = Outcome::Saved;
        } catch (const std::exception& e) {
            outcome.kind = Outcome::NotSaved;
            outcome.error = e.what();
        }
        return outcome;
    });
}

void StudyAnswers::read() {
    if (busy()) throw std::logic_error("StudyAnswers::read while a request is in flight");
    pending_ = std::async(std::launch::async, [this] {
        Outcome outcome;
        try {
            outcome.answers = study_.currentAnswers();
            outcome.kind = Outcome::Answers;
        } catch (const std::exception& e) {
            outcome.kind = Outcome::NotRead;
            outcome.error = e.what();
        }
        return outcome;
    });
}

std::optional<StudyAnswers::Outcome> StudyAnswers::poll() {
    if (!pending_.valid() || pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
        return std::nullopt;
    return pending_.get();
}

std::optional<StudyAnswers::Outcome> StudyAnswers::finish() {
    if (!pending_.valid()) return std::nullopt;
    return pending_.get();
}

}  // namespace mrc::xr
