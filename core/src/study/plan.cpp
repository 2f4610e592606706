#include "mrc/study/plan.h"

#include "mrc/study/questionnaire.h"
#include "mrc/util/error.h"
#include "mrc/util/text_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <sstream>

namespace mrc::study {

namespace fs = std::filesystem;
using nlohmann::json;

const RoomVisit* Participant::visit(const std::string& room) const {
    for (const RoomVisit& v : visits)
        if (v.room == room) return &v;
    return nullptr;
}

const Participant* StudyPlan::participant(const std::string& id) const {
    for (const Participant& p : participants)
        if (p.id == id) return &p;
    return nullptr;
}

const Room* StudyPlan::room(const std::string& id) const {
    for (const Room& r : rooms)
        if (r.id == id) return &r;
    return nullptr;
}

bool StudyPlan::hasCondition(const std::string& id) const { return std::find(conditions.begin(), conditions.end(), id) != conditions.end(); }

std::vector<QuestionnaireChoice> defaultQuestionnaires() {
    return {{"visual_consistency", ""}, {"alignment", ""}, {"nasa_tlx", "paper"}, {"ssq", ""}, {"umux_lite", "paper"}};
}

bool validParticipantId(const std::string& id) {
    if (id.empty() || id.size() > 32) return false;
    return std::all_of(id.begin(), id.end(), [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

json StudyPlan::toJson() const {
    json doc = {{"schema", "mrcompare.study-plan/1"}, {"name", name}, {"design", design}, {"conditions", conditions},
                {"headset_rates_reconstructions", headset_rates_reconstructions}};
    doc["rooms"] = json::array();
    for (const Room& r : rooms) doc["rooms"].push_back({{"id", r.id}, {"project", r.project}, {"assets", r.assets}});
    doc["questionnaires"] = json::array();
    for (const auto& q : questionnaires) doc["questionnaires"].push_back({{"id", q.id}, {"variant", q.variant}});
    doc["participants"] = json::array();
    for (const Participant& p : participants) {
        json visits = json::array();
        for (const RoomVisit& v : p.visits) visits.push_back({{"room", v.room}, {"conditions", v.conditions}});
        doc["participants"].push_back({{"id", p.id}, {"rooms", visits}});
    }
    return doc;
}

namespace {

std::string stringField(const json& j, const char* key, const std::string& source, const std::string& where, bool required = true) {
    if (!j.is_object() || !j.contains(key)) {
        if (!required) return {};
        throw FileError(source, where + "." + key + ": missing");
    }
    if (!j[key].is_string()) throw FileError(source, where + "." + key + ": expected a string");
    return j[key].get<std::string>();
}

std::vector<std::string> stringList(const json& j, const std::string& source, const std::string& where) {
    if (!j.is_array()) throw FileError(source, where + ": expected a list of names");
    std::vector<std::string> list;
    for (std::size_t k = 0; k < j.size(); ++k) {
        if (!j[k].is_string()) throw FileError(source, where + "[" + std::to_string(k) + "]: expected a string");
        list.push_back(j[k].get<std::string>());
    }
    return list;
}

const json& arrayField(const json& j, const char* key, const std::string& source) {
    if (!j.contains(key) || !j[key].is_array()) throw FileError(source, std::string(key) + ": expected a list");
    return j[key];
}

}  // namespace

StudyPlan StudyPlan::fromJson(const json& doc, const std::string& source) {
    if (!doc.is_object() || doc.value("schema", std::string()) != "mrcompare.study-plan/1")
        throw FileError(source, "not a study plan (schema mrcompare.study-plan/1)");
    StudyPlan plan;
    plan.name = stringField(doc, "name", source, "plan", false);
    plan.design = stringField(doc, "design", source, "plan");
    plan.conditions = stringList(doc.value("conditions", json()), source, "conditions");
    plan.headset_rates_reconstructions = doc.value("headset_rates_reconstructions", false);
    const json& rooms = arrayField(doc, "rooms", source);
    for (std::size_t k = 0; k < rooms.size(); ++k) {
        const std::string where = "rooms[" + std::to_string(k) + "]";
        Room room;
        room.id = stringField(rooms[k], "id", source, where);
        room.project = stringField(rooms[k], "project", source, where, false);
        if (rooms[k].contains("assets")) {
            if (!rooms[k]["assets"].is_object()) throw FileError(source, where + ".assets: expected an object");
            for (const auto& [condition, file] : rooms[k]["assets"].items()) {
                if (!file.is_string()) throw FileError(source, where + ".assets." + condition + ": expected a file name");
                room.assets[condition] = file.get<std::string>();
            }
        }
        plan.rooms.push_back(room);
    }
    const json& questionnaires = arrayField(doc, "questionnaires", source);
    for (std::size_t k = 0; k < questionnaires.size(); ++k) {
        const std::string where = "questionnaires[" + std::to_string(k) + "]";
        plan.questionnaires.push_back({stringField(questionnaires[k], "id", source, where), stringField(questionnaires[k], "variant", source, where, false)});
    }
    const json& participants = arrayField(doc, "participants", source);
    for (std::size_t k = 0; k < participants.size(); ++k) {
        const std::string where = "participants[" + std::to_string(k) + "]";
        Participant p;
        p.id = stringField(participants[k], "id", source, where);
        const json& visits = participants[k].value("rooms", json());
        if (!visits.is_array()) throw FileError(source, where + ".rooms: expected a list");
        for (std::size_t v = 0; v < visits.size(); ++v) {
            const std::string vw = where + ".rooms[" + std::to_string(v) + "]";
            p.visits.push_back({stringField(visits[v], "room", source, vw), stringList(visits[v].value("conditions", json()), source, vw + ".conditions")});
        }
        plan.participants.push_back(p);
    }
    return plan;
}

namespace {

std::string normalisedName(const std::string& text) {
    std::string out;
    for (unsigned char c : text)
        if (c != '-' && c != '_' && c != ' ' && c != '.') out.push_back(static_cast<char>(std::tolower(c)));
    return out;
}

// The files a project names: each asset's path, and its relative_path resolved against the project.
std::vector<std::pair<std::string, std::string>> projectAssets(const std::string& project) {
    return projectAssetFiles(readProjectDocument(project), project);
}

// The asset of `files` (a project's, projectAssets) matching `condition`; see matchAsset.
std::string matchAssetIn(const std::vector<std::pair<std::string, std::string>>& files, const std::string& project,
                         const std::string& condition) {
    std::vector<std::string> matches;
    const std::string wanted = normalisedName(condition);
    for (const auto& [named, found] : files)
        if (normalisedName(fs::path(named).stem().string()).find(wanted) != std::string::npos) matches.push_back(named);
    if (matches.size() == 1) return matches.front();
    std::string message = matches.empty() ? "no asset of " + project + " has '" + condition + "' in its file name"
                                          : "several assets of " + project + " match '" + condition + "':";
    for (const auto& m : matches) {
        message += ' ';
        message += fs::path(m).filename().string();
    }
    throw ParameterError(message + " (name the file: --asset ROOM:" + condition + "=FILE)");
}

}  // namespace

json readProjectDocument(const std::string& project) {
    json doc;
    try {
        doc = json::parse(readTextFile(project));
    } catch (const json::parse_error& e) {
        throw FileError(project, std::string("not valid JSON: ") + e.what(), FileLocation::atByte(e.byte));
    }
    if (!doc.is_object() || doc.value("schema", std::string()) != "mrcompare.project/1" || !doc.contains("assets") || !doc["assets"].is_array())
        throw FileError(project, "not a studio project (schema mrcompare.project/1)");
    return doc;
}

std::vector<std::pair<std::string, std::string>> projectAssetFiles(const json& doc, const std::string& project) {
    std::vector<std::pair<std::string, std::string>> files;  // (as named, as found)
    for (const json& a : doc["assets"]) {
        const std::string path = a.value("path", std::string());
        std::string found = path;
        const std::string relative = a.value("relative_path", std::string());
        if (!relative.empty() && fs::exists(fs::path(project).parent_path() / relative)) found = (fs::path(project).parent_path() / relative).string();
        files.emplace_back(path, found);
    }
    return files;
}

bool sameAssetFile(const std::string& a, const std::string& b) {
    std::error_code error;
    if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
    return fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
}

std::string matchAsset(const std::string& project, const std::string& condition) {
    return matchAssetIn(projectAssets(project), project, condition);
}

std::vector<std::string> planProblems(const StudyPlan& plan, bool check_files) {
    std::vector<std::string> problems;
    auto duplicates = [&](const std::vector<std::string>& ids, const std::string& what) {
        std::set<std::string> seen;
        for (const auto& id : ids) {
            if (id.empty()) problems.push_back("a " + what + " without a name");
            else if (!seen.insert(id).second) problems.push_back(what + " '" + id + "' comes twice");
        }
    };
    if (plan.conditions.empty()) problems.push_back("the plan has no conditions");
    if (plan.conditions.size() > 26) problems.push_back("at most 26 conditions (they are shown as the letters A-Z)");
    if (plan.rooms.empty()) problems.push_back("the plan has no rooms");
    if (plan.participants.empty()) problems.push_back("the plan has no participants");
    if (plan.design != "latin" && plan.design != "williams" && plan.design != "order_file")
        problems.push_back("unknown design '" + plan.design + "' (latin, williams or order_file)");
    duplicates(plan.conditions, "condition");
    std::vector<std::string> ids;
    for (const Room& r : plan.rooms) ids.push_back(r.id);
    duplicates(ids, "room");
    ids.clear();
    for (const Participant& p : plan.participants) {
        ids.push_back(p.id);
        if (!p.id.empty() && !validParticipantId(p.id))
            problems.push_back("participant id '" + p.id + "' is not a pseudonym (1-32 letters, digits, '_' or '-'; no names)");
    }
    duplicates(ids, "participant");
    std::set<std::string> questionnaire_ids;
    for (const auto& q : plan.questionnaires) {
        try {
            builtinQuestionnaire(q.id, q.variant);
        } catch (const std::exception& e) {
            problems.push_back(e.what());
        }
        if (!questionnaire_ids.insert(q.id).second) problems.push_back("questionnaire " + q.id + " comes twice");
    }
    if (questionnaire_ids.count("nasa_tlx_weights") && !questionnaire_ids.count("nasa_tlx"))
        problems.push_back("nasa_tlx_weights needs nasa_tlx in the plan too");
    const std::set<std::string> all(plan.conditions.begin(), plan.conditions.end());
    for (const Participant& p : plan.participants) {
        std::set<std::string> rooms_seen;
        for (const RoomVisit& v : p.visits) {
            if (!plan.room(v.room)) problems.push_back(p.id + ": room '" + v.room + "' is not in the plan");
            if (!rooms_seen.insert(v.room).second) problems.push_back(p.id + ": room '" + v.room + "' comes twice");
            const std::set<std::string> given(v.conditions.begin(), v.conditions.end());
            if (given != all || v.conditions.size() != all.size())
                problems.push_back(p.id + " in " + v.room + ": the order must name every condition once (" + std::to_string(v.conditions.size()) +
                                   " given)");
        }
        if (rooms_seen.size() != plan.rooms.size() && p.visits.size() == rooms_seen.size())
            problems.push_back(p.id + ": visits " + std::to_string(rooms_seen.size()) + " of the " + std::to_string(plan.rooms.size()) + " rooms");
    }
    for (const Room& r : plan.rooms) {
        for (const auto& [condition, file] : r.assets)
            if (!all.count(condition)) problems.push_back("room " + r.id + ": asset for unknown condition '" + condition + "'");
        if (r.project.empty()) continue;
        if (check_files && !fs::exists(r.project)) {  // one line, not one per condition as well
            problems.push_back("room " + r.id + ": project " + r.project + " is missing");
            continue;
        }
        for (const auto& c : plan.conditions)
            if (!r.assets.count(c)) problems.push_back("room " + r.id + ": no asset for condition '" + c + "'");
        if (!check_files) continue;
        try {
            const auto files = projectAssets(r.project);
            for (const auto& [condition, file] : r.assets) {
                auto in_project = std::find_if(files.begin(), files.end(), [&](const auto& f) { return sameAssetFile(f.first, file) || sameAssetFile(f.second, file); });
                if (in_project == files.end())
                    problems.push_back("room " + r.id + ": " + file + " (condition " + condition + ") is not an asset of " + r.project);
                else if (!fs::exists(in_project->second))
                    problems.push_back("room " + r.id + ": " + file + " (condition " + condition + ") is missing");
            }
        } catch (const std::exception& e) {
            problems.push_back("room " + r.id + ": " + e.what());
        }
    }
    return problems;
}

namespace {

std::vector<std::string> splitOrder(const std::string& text) {
    std::vector<std::string> names;
    std::string current;
    for (char c : text) {
        if (c == ' ' || c == ';' || c == '|' || c == '\t') {
            if (!current.empty()) names.push_back(current);
            current.clear();
        } else {
            current.push_back(c);
        }
    }
    if (!current.empty()) names.push_back(current);
    return names;
}

// participant,room,conditions (space-, ';'- or '|'-separated), one line per participant and room;
// '#' comments and a header line are skipped. The rooms come in the order of their lines.
std::vector<Participant> readOrderFile(const std::string& path, const std::vector<std::string>& conditions) {
    std::istringstream in(readTextFile(path));
    std::vector<Participant> participants;
    std::string line;
    for (std::uint64_t number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> fields;
        std::stringstream s(line);
        for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
        if (number == 1 && !fields.empty() && normalisedName(fields[0]) == "participant") continue;
        if (fields.size() != 3) throw FileError(path, "expected participant,room,conditions", FileLocation::atLine(number));
        for (auto& f : fields) {
            while (!f.empty() && f.front() == ' ') f.erase(f.begin());
            while (!f.empty() && f.back() == ' ') f.pop_back();
        }
        RoomVisit visit{fields[1], splitOrder(fields[2])};
        // Letters (ABECD) for the conditions in the plan's order.
        if (visit.conditions.size() == 1 && visit.conditions[0].size() == conditions.size() &&
            std::all_of(visit.conditions[0].begin(), visit.conditions[0].end(), [](char c) { return c >= 'A' && c <= 'Z'; })) {
            std::vector<std::string> named;
            for (char c : visit.conditions[0]) {
                if (c - 'A' >= static_cast<int>(conditions.size())) throw FileError(path, std::string("no condition ") + c, FileLocation::atLine(number));
                named.push_back(conditions[c - 'A']);
            }
            visit.conditions = named;
        }
        for (const auto& c : visit.conditions)
            if (std::find(conditions.begin(), conditions.end(), c) == conditions.end())
                throw FileError(path, "condition '" + c + "' is not one of --conditions", FileLocation::atLine(number));
        auto p = std::find_if(participants.begin(), participants.end(), [&](const Participant& x) { return x.id == fields[0]; });
        if (p == participants.end()) {
            participants.push_back({fields[0], {}});
            p = participants.end() - 1;
        }
        p->visits.push_back(visit);
    }
    if (participants.empty()) throw FileError(path, "no orders in the file");
    return participants;
}

}  // namespace

StudyPlan makePlan(const PlanRequest& request) {
    StudyPlan plan;
    plan.name = request.name;
    plan.conditions = request.conditions;
    plan.questionnaires = request.questionnaires;
    plan.headset_rates_reconstructions = request.headset_rates_reconstructions;
    std::vector<std::string> problems;
    for (const RoomRequest& r : request.rooms) {
        Room room{r.id, r.project.empty() ? std::string() : fs::absolute(r.project).lexically_normal().string(), {}};
        for (const auto& [condition, file] : r.assets) room.assets[condition] = fs::absolute(file).lexically_normal().string();
        if (!room.project.empty() && fs::exists(room.project)) {
            std::vector<std::pair<std::string, std::string>> files;  // read once for all the room's conditions
            bool readable = true;
            try {
                files = projectAssets(room.project);
            } catch (const std::exception& e) {
                problems.push_back("room " + r.id + ": " + e.what());
                readable = false;
            }
            for (const auto& c : request.conditions) {
                if (room.assets.count(c) || !readable) continue;
                try {
                    room.assets[c] = matchAssetIn(files, room.project, c);
                } catch (const std::exception& e) {
                    problems.push_back("room " + r.id + ": " + e.what());
                }
            }
        }
        plan.rooms.push_back(room);
    }
    if (!request.order_file.empty()) {
        plan.design = "order_file";
        plan.participants = readOrderFile(request.order_file, request.conditions);
    } else {
        plan.design = request.design;
        const Design design = designFromName(request.design);
        std::vector<std::string> ids = request.participant_ids;
        if (ids.empty()) {
            if (request.participants < 1) throw ParameterError("a study needs at least one participant (--participants N)");
            for (int p = 1; p <= request.participants; ++p) {
                char id[16];
                std::snprintf(id, sizeof id, request.participants < 100 ? "P%02d" : "P%03d", p);
                ids.push_back(id);
            }
        }
        const int n = static_cast<int>(request.conditions.size());
        if (n < 1) throw ParameterError("a study needs at least one condition (--conditions A,B,...)");
        if (request.rooms.empty()) throw ParameterError("a study needs at least one room (--rooms NAME[=PROJECT],...)");
        for (std::size_t p = 0; p < ids.size(); ++p) {
            Participant participant{ids[p], {}};
            const Order conditions = conditionOrder(design, n, static_cast<int>(p));
            for (int r : roomOrder(static_cast<int>(request.rooms.size()), static_cast<int>(p))) {
                RoomVisit visit{request.rooms[r].id, {}};
                for (int c : conditions) visit.conditions.push_back(request.conditions[c]);
                participant.visits.push_back(visit);
            }
            plan.participants.push_back(participant);
        }
    }
    for (const auto& p : planProblems(plan)) problems.push_back(p);
    if (!problems.empty()) {
        std::string message = "the study plan cannot be used:";
        for (const auto& p : problems) message += "\n  - " + p;
        throw ParameterError(message);
    }
    return plan;
}

}  // namespace mrc::study
