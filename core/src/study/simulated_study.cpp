#include "mrc/study/simulated_study.h"

#include "mrc/study/database.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace mrc::study {

namespace {

double logisticNoise(Random& random) {
    const double u = std::clamp(random.uniform(), 1e-12, 1 - 1e-12);
    return std::log(u / (1 - u));
}

// A latent value cut into the scale's points at thresholds spread evenly about `centre`
// (0.75 latent units apart, so neighbouring points are both used).
double cut(const Scale& scale, double latent, double centre) {
    const int points = scale.points();
    int k = 0;
    while (k < points - 1 && latent > centre + 0.75 * (k + 1 - 0.5 * points)) ++k;
    return scale.value(k);
}

double clampToScale(const Scale& scale, double value) {
    const double stepped = scale.min + std::round((value - scale.min) / scale.step) * scale.step;
    return std::clamp(stepped, scale.min, scale.max);
}

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

std::int64_t writeSimulatedStudy(const std::string& path, const SimulatedStudyRequest& request) {
    const std::size_t n = request.conditions.size();
    if (n < 2 || request.visual_quality.size() != n || request.registration_quality.size() != n)
        throw ParameterError("a simulated study needs at least two conditions, each with a visual and a registration quality");
    if (request.participants < 1 || request.rooms.empty()) throw ParameterError("a simulated study needs participants and rooms");
    PlanRequest plan_request;
    plan_request.name = "Simulated study (seed " + std::to_string(request.seed) + ")";
    plan_request.conditions = request.conditions;
    for (const std::string& room : request.rooms) plan_request.rooms.push_back({room, "", {}});
    plan_request.participants = request.participants;
    plan_request.design = request.design;
    if (request.tlx_weights) plan_request.questionnaires.push_back({"nasa_tlx_weights", ""});
    // A study made by this simulator may be made again (a demo run twice); any other is kept as
    // StudyDatabase::create keeps it (never replaced once it holds answers).
    if (std::filesystem::exists(path)) {
        bool simulated = false;
        try {
            simulated = StudyDatabase(path).note("simulated") == "true";
        } catch (const Error&) {
        }
        if (simulated)
            for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    }
    StudyDatabase::create(path, makePlan(plan_request));
    StudyDatabase study(path);
    const StudyPlan& plan = study.plan();
    Random random(request.seed * 104729 + 17);

    // Qualities per room: the given effects plus the room-to-room spread.
    std::map<std::string, std::vector<double>> visual, registration;
    for (const std::string& room : request.rooms)
        for (std::size_t c = 0; c < n; ++c) {
            visual[room].push_back(request.visual_quality[c] + random.normal(0, request.room_spread));
            registration[room].push_back(request.registration_quality[c] + random.normal(0, request.room_spread));
        }
    // Items: how strongly each follows its quality (loading) and where its middle lies.
    std::map<std::string, std::pair<double, double>> item_shape;
    for (const Questionnaire& q : study.questionnaires())
        for (const Item& item : q.items) item_shape[q.id + "/" + item.id] = {random.uniform(0.7, 1.3), random.normal(0, 0.3)};

    std::int64_t stored = 0;
    for (const Participant& p : plan.participants) {
        std::vector<std::pair<AnswerKey, double>> answers;
        const double b = random.normal(0, request.participant_sigma);        // rates everything higher or lower
        const double workload = random.normal(4.0, 1.3);                      // TLX level on 0..10
        const double susceptibility = std::fabs(random.normal(0, 0.8));      // to simulator sickness
        const double usability = random.normal(0.0, 0.6);
        for (const RoomVisit& visit : p.visits) {
            for (const Questionnaire& q : study.questionnaires()) {
                if (q.rated == Rated::PerReconstruction) {
                    for (const std::string& condition : visit.conditions) {
                        const auto c = static_cast<std::size_t>(std::find(plan.conditions.begin(), plan.conditions.end(), condition) - plan.conditions.begin());
                        const bool about_registration = q.id == "alignment";
                        const double quality = (about_registration ? registration : visual)[visit.room][c];
                        for (const Item& item : q.items) {
                            const auto [loading, offset] = item_shape[q.id + "/" + item.id];
                            double latent = loading * quality + b + offset + logisticNoise(random);
                            if (!item.higher_is_better) latent = -latent;
                            // Reconstructions look worse than the room itself: the bipolar scale's middle is "the same".
                            const double centre = q.id == "visual_consistency" ? 0.8 : 0.0;
                            answers.push_back({{p.id, visit.room, condition, q.id, item.id}, cut(q.scale, latent, centre)});
                        }
                    }
                    continue;
                }
                const double span = q.scale.max - q.scale.min;
                for (const Item& item : q.items) {
                    const auto offset = item_shape[q.id + "/" + item.id].second;
                    double value = 0;
                    if (q.id == "nasa_tlx") {
                        const double base = item.id == "physical" ? workload - 2.0 : workload;
                        value = q.scale.min + span * (base + 2 * offset + random.normal(0, 1.2)) / 10.0;
                    } else if (q.id == "ssq") {
                        value = susceptibility + offset - 0.5 + random.normal(0, 0.5);
                    } else if (q.id == "umux_lite") {
                        value = q.scale.min + span * (0.72 + 0.12 * usability + 0.05 * offset + random.normal(0, 0.1));
                    } else if (q.id == "nasa_tlx_weights") {
                        // Mental demand and effort weigh most in a viewing task; physical least.
                        static const std::map<std::string, double> importance = {{"mental", 1.2}, {"effort", 0.8}, {"temporal", 0.3},
                                                                                 {"performance", 0.5}, {"frustration", 0.1}, {"physical", -0.8}};
                        const double d = importance.at(item.pair.at(0)) - importance.at(item.pair.at(1));
                        value = random.uniform() < logistic(1.5 * d) ? 1.0 : 2.0;
                    } else {
                        value = q.scale.min + span * random.uniform();
                    }
                    answers.push_back({{p.id, visit.room, "", q.id, item.id}, clampToScale(q.scale, value)});
                }
            }
        }
        stored += static_cast<std::int64_t>(study.recordAll(answers, "simulator").size());
    }

    // The registration measures each reconstruction would have had.
    nlohmann::json measures = nlohmann::json::array();
    for (const std::string& room : request.rooms)
        for (std::size_t c = 0; c < n; ++c) {
            const double a = registration[room][c];
            const double median_cm = 1.4 * std::exp(-0.6 * a) * std::exp(random.normal(0, 0.1));
            const auto add = [&](const char* metric, double value, bool higher_is_better) {
                measures.push_back({{"room", room}, {"condition", request.conditions[c]}, {"metric", metric}, {"value", value},
                                    {"higher_is_better", higher_is_better}, {"source", "simulated"}});
            };
            add("residual_median_cm", median_cm, false);
            add("within_2cm", logistic(1.8 * (2.0 - median_cm) + random.normal(0, 0.2)), true);
            add("inlier_rmse_cm", 1.25 * median_cm * std::exp(random.normal(0, 0.08)), false);
            add("fitness", 0.45 + 0.4 * logistic(a + random.normal(0, 0.3)), true);
        }
    study.setNote("objective_measures", measures.dump());
    study.setNote("simulated", "true");
    study.setNote("simulation", nlohmann::json({{"seed", request.seed},
                                                {"participants", request.participants},
                                                {"conditions", request.conditions},
                                                {"visual_quality", request.visual_quality},
                                                {"registration_quality", request.registration_quality},
                                                {"room_spread", request.room_spread},
                                                {"participant_sigma", request.participant_sigma}})
                                    .dump());
    return stored;
}

}  // namespace mrc::study
