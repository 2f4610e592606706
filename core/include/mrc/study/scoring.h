// Questionnaire scores, each computed only from a complete set of answers (a score from part of
// a questionnaire would be silent garbage):
//  - NASA-TLX: each subscale on 0-100 (a 0-10 answer times 10), raw TLX = their mean; with all 15
//    pairwise answers also the weighted TLX = sum(w_i * r_i) / 15, w_i = pairs subscale i won.
//  - SSQ (Kennedy et al. 1993): nausea = sum N * 9.54, oculomotor = sum O * 7.58,
//    disorientation = sum D * 13.92, total = (sum N + sum O + sum D) * 3.74; items in two
//    subscales count in both.
//  - UMUX-LITE (Lewis et al. 2013): (i1 + i2 - 2 min) / (2 (max - min)) * 100, i.e.
//    (i1 + i2 - 2) * 100/12 on the standard 1-7 scale; and its SUS equivalent 0.65 * score + 22.9
//    (validated for 1-7 items; said so in the score's name for other scales).
// The per-item questionnaires (visual consistency, alignment) have no composite score: their
// answers are the data.
#pragma once

#include "mrc/study/database.h"
#include "mrc/study/questionnaire.h"

#include <map>
#include <string>
#include <vector>

namespace mrc::study {

struct Score {
    std::string name;  // "raw_tlx", "weighted_tlx", "mental", ..., "ssq_total", "umux_lite", ...
    double value = 0;
};

// answers: item id -> value. tlx_weights: the nasa_tlx_weights answers (item id -> 1 or 2), or
// nullptr. Returns nothing when an item is missing.
std::vector<Score> scoreQuestionnaire(const Questionnaire& questionnaire, const std::map<std::string, double>& answers,
                                      const std::map<std::string, double>* tlx_weights = nullptr,
                                      const Questionnaire* tlx_weights_questionnaire = nullptr);

// One participant's scores of one questionnaire in one room.
struct ParticipantScores {
    std::string participant, room;
    const Questionnaire* questionnaire = nullptr;  // one of `questionnaires`
    std::vector<Score> scores;
};

// Every questionnaire each participant answered in each room they visit (in the plan's order of
// participants and visits, then the questionnaires'), scored from the current answers; with the
// nasa_tlx_weights answers of that room when the study has them.
std::vector<ParticipantScores> scoreAnswers(const StudyPlan& plan, const std::vector<Questionnaire>& questionnaires, const std::vector<Answer>& current);

}  // namespace mrc::study
