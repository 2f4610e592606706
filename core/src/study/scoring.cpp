#include "mrc/study/scoring.h"

#include <tuple>

namespace mrc::study {

namespace {

bool complete(const Questionnaire& q, const std::map<std::string, double>& answers) {
    for (const Item& item : q.items)
        if (!answers.count(item.id)) return false;
    return true;
}

std::vector<Score> tlx(const Questionnaire& q, const std::map<std::string, double>& answers, const std::map<std::string, double>* weights,
                       const Questionnaire* weights_q) {
    std::vector<Score> scores;
    const double to_100 = 100.0 / q.scale.max;  // 0-10 answers times 10; 0-100 as they are
    std::map<std::string, double> rating;
    double sum = 0;
    for (const Item& item : q.items) {
        rating[item.id] = answers.at(item.id) * to_100;
        sum += rating[item.id];
    }
    scores.push_back({"raw_tlx", sum / static_cast<double>(q.items.size())});
    if (weights && weights_q && complete(*weights_q, *weights)) {
        std::map<std::string, int> won;
        for (const Item& pair : weights_q->items)
            if (pair.pair.size() == 2) ++won[pair.pair[weights->at(pair.id) <= 1.5 ? 0 : 1]];
        double weighted = 0;
        for (const auto& [id, r] : rating) weighted += won[id] * r;
        scores.push_back({"weighted_tlx", weighted / 15.0});
        for (const Item& item : q.items) scores.push_back({"weight_" + item.id, static_cast<double>(won[item.id])});
    }
    for (const Item& item : q.items) scores.push_back({item.id, rating[item.id]});
    return scores;
}

std::vector<Score> ssq(const Questionnaire& q, const std::map<std::string, double>& answers) {
    double n = 0, o = 0, d = 0;
    for (const Item& item : q.items)
        for (const std::string& s : item.subscales) {
            const double v = answers.at(item.id);
            if (s == "nausea") n += v;
            else if (s == "oculomotor") o += v;
            else if (s == "disorientation") d += v;
        }
    return {{"ssq_nausea", n * 9.54}, {"ssq_oculomotor", o * 7.58}, {"ssq_disorientation", d * 13.92}, {"ssq_total", (n + o + d) * 3.74}};
}

std::vector<Score> umuxLite(const Questionnaire& q, const std::map<std::string, double>& answers) {
    double sum = 0;
    for (const Item& item : q.items) sum += answers.at(item.id);
    const double span = q.scale.max - q.scale.min;
    const double score = (sum - 2 * q.scale.min) / (2 * span) * 100.0;
    // The SUS regression was fitted on 7-point items; on another scale its name says so.
    const bool seven_point = q.scale.min == 1 && q.scale.max == 7;
    return {{"umux_lite", score}, {seven_point ? "sus_equivalent" : "sus_equivalent_unvalidated_scale", 0.65 * score + 22.9}};
}

}  // namespace

std::vector<Score> scoreQuestionnaire(const Questionnaire& q, const std::map<std::string, double>& answers,
                                      const std::map<std::string, double>* tlx_weights, const Questionnaire* tlx_weights_questionnaire) {
    if (!complete(q, answers)) return {};
    if (q.id == "nasa_tlx") return tlx(q, answers, tlx_weights, tlx_weights_questionnaire);
    if (q.id == "ssq") return ssq(q, answers);
    if (q.id == "umux_lite") return umuxLite(q, answers);
    return {};
}

std::vector<ParticipantScores> scoreAnswers(const StudyPlan& plan, const std::vector<Questionnaire>& questionnaires, const std::vector<Answer>& current) {
    std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, double>> sets;  // (participant, room, questionnaire) -> item -> value
    for (const Answer& a : current) sets[{a.key.participant, a.key.room, a.key.questionnaire}][a.key.item] = a.value;
    const Questionnaire* weights_q = nullptr;
    for (const Questionnaire& q : questionnaires)
        if (q.id == "nasa_tlx_weights") weights_q = &q;
    std::vector<ParticipantScores> out;
    for (const Participant& p : plan.participants)
        for (const RoomVisit& v : p.visits)
            for (const Questionnaire& q : questionnaires) {
                auto it = sets.find({p.id, v.room, q.id});
                if (it == sets.end()) continue;
                auto w = sets.find({p.id, v.room, "nasa_tlx_weights"});
                out.push_back({p.id, v.room, &q, scoreQuestionnaire(q, it->second, w == sets.end() ? nullptr : &w->second, weights_q)});
            }
    return out;
}

}  // namespace mrc::study
