// What a participant still has to answer in a room: every item of every per-reconstruction
// questionnaire for each condition (in the participant's order there), and every per-room item.
#pragma once

#include "mrc/study/database.h"

#include <vector>

namespace mrc::study {

std::vector<AnswerKey> expectedAnswers(const StudyPlan& plan, const std::vector<Questionnaire>& questionnaires, const std::string& participant,
                                       const std::string& room);

struct Progress {
    int answered = 0, expected = 0;
    std::vector<AnswerKey> missing;  // in the order they are asked
};
Progress progressOf(const StudyPlan& plan, const std::vector<Questionnaire>& questionnaires, const std::vector<Answer>& current,
                    const std::string& participant, const std::string& room);


}  // namespace mrc::study
