#include "mrc/study/progress.h"

#include <set>
#include <tuple>

namespace mrc::study {

std::vector<AnswerKey> expectedAnswers(const StudyPlan& plan, const std::vector<Questionnaire>& questionnaires, const std::string& participant,
                                       const std::string& room) {
    std::vector<AnswerKey> keys;
    const Participant* p = plan.participant(participant);
    const RoomVisit* visit = p ? p->visit(room) : nullptr;
    if (!visit) return keys;
    for (const Questionnaire& q : questionnaires) {
        if (q.rated == Rated::PerReconstruction) {
            for (const Item& item : q.items)
                for (const std::string& c : visit->conditions) keys.push_back({participant, room, c, q.id, item.id});
        } else {
            for (const Item& item : q.items) keys.push_back({participant, room, "", q.id, item.id});
        }
    }
    return keys;
}

Progress progressOf(const StudyPlan& plan, const std::vector<Questionnaire>& questionnaires, const std::vector<Answer>& current,
                    const std::string& participant, const std::string& room) {
    std::set<std::tuple<std::string, std::string, std::string>> have;
    for (const Answer& a : current)
        if (a.key.participant == participant && a.key.room == room) have.insert({a.key.condition, a.key.questionnaire, a.key.item});
    Progress progress;
    for (const AnswerKey& k : expectedAnswers(plan, questionnaires, participant, room)) {
        ++progress.expected;
        if (have.count({k.condition, k.questionnaire, k.item})) ++progress.answered;
        else progress.missing.push_back(k);
    }
    return progress;
}

}  // namespace mrc::study
