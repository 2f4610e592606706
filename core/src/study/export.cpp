#include "mrc/study/export.h"

#include "mrc/study/scoring.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mrc::study {

namespace fs = std::filesystem;

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}

class CsvWriter {
public:
    explicit CsvWriter(std::vector<std::string> header) : columns_(header.size()) { row(header); }
    void row(const std::vector<std::string>& fields) {
        if (fields.size() != columns_) throw Error("internal: a CSV row of the wrong width");
        for (std::size_t k = 0; k < fields.size(); ++k) text_ << (k ? "," : "") << csvField(fields[k]);
        text_ << "\n";
    }
    std::string text() const { return text_.str(); }

private:
    std::size_t columns_;
    std::ostringstream text_;
};

// 1-based positions: the room among the participant's rooms, the condition in its order there.
struct Positions {
    std::string room, condition;
};

Positions positionsOf(const StudyPlan& plan, const AnswerKey& key) {
    Positions p;
    const Participant* participant = plan.participant(key.participant);
    if (!participant) return p;
    for (std::size_t r = 0; r < participant->visits.size(); ++r) {
        if (participant->visits[r].room != key.room) continue;
        p.room = std::to_string(r + 1);
        const auto& order = participant->visits[r].conditions;
        if (auto it = std::find(order.begin(), order.end(), key.condition); it != order.end()) p.condition = std::to_string(it - order.begin() + 1);
    }
    return p;
}

std::string write(const fs::path& folder, const std::string& name, const CsvWriter& csv) {
    const std::string path = (folder / name).string();
    writeFileAtomically(path, [&](std::ostream& out) { out << csv.text(); });
    return path;
}

}  // namespace

std::vector<std::string> exportCsv(StudyDatabase& study, const std::string& folder_name) {
    const fs::path folder(folder_name);
    std::error_code error;
    fs::create_directories(folder, error);
    if (!fs::is_directory(folder)) throw FileError(folder_name, "cannot make the export folder");
    const StudyPlan& plan = study.plan();
    std::vector<std::string> written;

    const auto all = study.allAnswers();
    std::map<std::int64_t, int> revisions;  // answer id -> earlier values
    std::map<std::int64_t, bool> replaced;
    for (const Answer& a : all)
        if (a.replaces) {
            revisions[a.id] = revisions[a.replaces] + 1;
            replaced[a.replaces] = true;
        }

    CsvWriter answers({"participant", "room", "room_position", "condition", "condition_position", "questionnaire", "variant", "item", "value",
                       "scale_min", "scale_max", "device", "entered_at", "answer_id", "earlier_values"});
    const auto current = study.currentAnswers();
    for (const Answer& a : current) {
        const Questionnaire* q = study.questionnaire(a.key.questionnaire);
        const Positions pos = positionsOf(plan, a.key);
        answers.row({a.key.participant, a.key.room, pos.room, a.key.condition, pos.condition, a.key.questionnaire, q ? q->variant : "", a.key.item,
                     number(a.value), q ? number(q->scale.min) : "", q ? number(q->scale.max) : "", a.device, a.entered_at, std::to_string(a.id),
                     std::to_string(revisions[a.id])});
    }
    written.push_back(write(folder, "answers.csv", answers));

    CsvWriter history({"answer_id", "replaces", "participant", "room", "condition", "questionnaire", "item", "value", "device", "entered_at", "current"});
    for (const Answer& a : all)
        history.row({std::to_string(a.id), a.replaces ? std::to_string(a.replaces) : "", a.key.participant, a.key.room, a.key.condition,
                     a.key.questionnaire, a.key.item, number(a.value), a.device, a.entered_at, replaced[a.id] ? "FALSE" : "TRUE"});
    written.push_back(write(folder, "answer_history.csv", history));

    // Scores of the per-room questionnaires, from complete sets of current answers.
    CsvWriter scores({"participant", "room", "room_position", "questionnaire", "variant", "score", "value"});
    for (const ParticipantScores& set : scoreAnswers(plan, study.questionnaires(), current)) {
        const Positions pos = positionsOf(plan, {set.participant, set.room, "", set.questionnaire->id, ""});
        for (const Score& s : set.scores)
            scores.row({set.participant, set.room, pos.room, set.questionnaire->id, set.questionnaire->variant, s.name, number(s.value)});
    }
    written.push_back(write(folder, "scores.csv", scores));

    // The headset sessions and their logs.
    CsvWriter sessions({"session", "participant", "room", "started_at", "ended_at", "ended_reason", "log_path", "log_found"});
    CsvWriter events({"participant", "room", "session", "t_s", "kind", "condition", "detail"});
    CsvWriter viewing({"participant", "room", "session", "condition", "seconds_shown"});
    for (const SessionRecord& s : study.sessions()) {
        std::ifstream log(s.log_path);
        sessions.row({std::to_string(s.id), s.participant, s.room, s.started_at, s.ended_at, s.ended_reason, s.log_path, log ? "TRUE" : "FALSE"});
        if (!log) continue;
        std::vector<std::string> conditions;  // headset index -> condition, from the session line
        std::map<std::string, double> shown;
        double last_t = -1;
        std::string last_condition;
        auto conditionAt = [&](const nlohmann::json& index) -> std::string {
            if (!index.is_number_unsigned() || index.get<std::size_t>() >= conditions.size()) return "";
            return conditions[index.get<std::size_t>()];
        };
        for (std::string line; std::getline(log, line);) {
            nlohmann::json j;
            try {
                j = nlohmann::json::parse(line);
            } catch (const nlohmann::json::parse_error&) {
                continue;  // the line being written when the process died
            }
            if (!j.is_object()) continue;
            const std::string kind = j.value("kind", "");
            const double t = j.contains("t_s") && j["t_s"].is_number() ? j["t_s"].get<double>() : 0.0;
            if (kind == "session" && j.contains("conditions") && j["conditions"].is_array())
                for (const auto& c : j["conditions"]) conditions.push_back(c.is_string() ? c.get<std::string>() : "");
            if (kind == "pose") {
                const std::string condition = conditionAt(j.value("reconstruction", nlohmann::json()));
                if (last_t >= 0 && !last_condition.empty()) shown[last_condition] += t - last_t;
                last_t = t;
                last_condition = condition;
                continue;
            }
            std::string condition = j.contains("index") ? conditionAt(j["index"]) : "";
            nlohmann::json detail = j;
            detail.erase("kind");
            detail.erase("t_s");
            events.row({s.participant, s.room, std::to_string(s.id), number(t), kind, condition, detail.dump()});
        }
        for (const auto& [condition, seconds] : shown) viewing.row({s.participant, s.room, std::to_string(s.id), condition, number(seconds)});
    }
    written.push_back(write(folder, "sessions.csv", sessions));
    written.push_back(write(folder, "session_events.csv", events));
    written.push_back(write(folder, "viewing_time.csv", viewing));
    return written;
}

}  // namespace mrc::study
