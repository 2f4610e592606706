// mrcompare study plan|show|answer|record|export: the user study without a window (docs/study.md);
// fit is in study_fit.cpp, simulate|analyse|report in study_report.cpp.
//   plan    builds the orders (Latin square, Williams design or an order file) into a new study
//   show    the plan and each participant's progress
//   answer  stores one answer; record stores a stream of them (JSON Lines on stdin), saying
//           "saved" for each only once it is on disk
//   export  tidy CSV for R and pandas
#include "../command.h"
#include "mrc/study/database.h"
#include "mrc/study/export.h"
#include "mrc/study/progress.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>

namespace mrc::cli {
namespace {

using nlohmann::json;

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream s(text);
    for (std::string part; std::getline(s, part, ',');)
        if (!part.empty()) parts.push_back(part);
    return parts;
}

json answerJson(const study::Answer& a) {
    return {{"saved", a.id}, {"participant", a.key.participant}, {"room", a.key.room}, {"condition", a.key.condition},
            {"questionnaire", a.key.questionnaire}, {"item", a.key.item}, {"value", a.value}, {"device", a.device},
            {"entered_at", a.entered_at}, {"replaces", a.replaces ? json(a.replaces) : json(nullptr)}};
}

void addPlan(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand("plan", "Make a study: conditions, rooms, participants and their orders");
    struct Arguments {
        std::string conditions, rooms, design = "latin", out, order_file, participant_ids, questionnaires, name = "study";
        int participants = 0;
        std::vector<std::string> assets;
        bool tlx_weights = false, headset_rates = false;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("--conditions", a->conditions, "The reconstructions compared, comma-separated (e.g. splatfacto,mcmc,scaniverse)")->required();
    command->add_option("--rooms", a->rooms,
                        "The rooms, comma-separated, each NAME=PROJECT.mrcproj (the studio project whose assets are the "
                        "conditions' registered reconstructions) or NAME alone (answers from the console only)")
        ->required();
    command->add_option("--participants", a->participants, "How many participants (ids P01, P02, ...)");
    command->add_option("--participant-ids", a->participant_ids, "Pseudonymous ids instead, comma-separated (no names)");
    command->add_option("--design", a->design, "Condition order: latin (the paper's Latin square) or williams (carry-over balanced)")
        ->capture_default_str();
    command->add_option("--order-file", a->order_file, "Orders from a CSV file instead: participant,room,conditions (names or letters ABECD)");
    command->add_option("--asset", a->assets,
                        "ROOM:CONDITION=FILE: the project asset showing CONDITION in ROOM (default: the asset whose file name "
                        "contains the condition's name)");
    command->add_option("--questionnaires", a->questionnaires,
                        "ID[:VARIANT],... asked (default: visual_consistency, alignment, nasa_tlx:paper, ssq, umux_lite:paper)");
    command->add_flag("--tlx-weights", a->tlx_weights, "Also the 15 NASA-TLX pairwise comparisons (weighted TLX)");
    command->add_flag("--headset-rates-reconstructions", a->headset_rates,
                      "The headset panel offers the per-reconstruction items too (default: the experimenter enters them)");
    command->add_option("--name", a->name, "The study's name")->capture_default_str();
    command->add_option("--out", a->out, "The study file to write (.mrcstudy); without it the plan is only printed");
    command->callback([&context, a] {
        context.action = [&context, a] {
            study::PlanRequest request;
            request.name = a->name;
            request.conditions = splitList(a->conditions);
            for (const std::string& room : splitList(a->rooms)) {
                const auto eq = room.find('=');
                request.rooms.push_back({room.substr(0, eq), eq == std::string::npos ? "" : room.substr(eq + 1), {}});
            }
            for (const std::string& asset : a->assets) {
                const auto colon = asset.find(':'), eq = asset.find('=');
                if (colon == std::string::npos || eq == std::string::npos || eq < colon)
                    throw ParameterError("--asset " + asset + ": expected ROOM:CONDITION=FILE");
                const std::string room = asset.substr(0, colon);
                bool found = false;
                for (auto& r : request.rooms)
                    if (r.id == room) {
                        r.assets[asset.substr(colon + 1, eq - colon - 1)] = asset.substr(eq + 1);
                        found = true;
                    }
                if (!found) throw ParameterError("--asset " + asset + ": no room '" + room + "' in --rooms");
            }
            request.participants = a->participants;
            request.participant_ids = splitList(a->participant_ids);
            request.design = a->design;
            request.order_file = a->order_file;
            request.headset_rates_reconstructions = a->headset_rates;
            if (!a->questionnaires.empty()) {
                request.questionnaires.clear();
                for (const std::string& q : splitList(a->questionnaires)) {
                    const auto colon = q.find(':');
                    request.questionnaires.push_back({q.substr(0, colon), colon == std::string::npos ? "" : q.substr(colon + 1)});
                }
            }
            if (a->tlx_weights) request.questionnaires.push_back({"nasa_tlx_weights", ""});
            const study::StudyPlan plan = study::makePlan(request);
            if (!a->out.empty()) study::StudyDatabase::create(a->out, plan);
            if (context.json) {
                context.out << plan.toJson().dump(2) << "\n";
            } else {
                for (const auto& p : plan.participants) {
                    context.out << p.id << ":";
                    for (const auto& v : p.visits) {
                        context.out << "  " << v.room << " ";
                        for (std::size_t k = 0; k < v.conditions.size(); ++k) context.out << (k ? "," : "") << v.conditions[k];
                    }
                    context.out << "\n";
                }
                if (!a->out.empty()) context.out << "study written to " << a->out << "\n";
            }
            return 0;
        };
    });
}

void addShow(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand("show", "A study's plan and each participant's progress");
    auto file = std::make_shared<std::string>();
    command->add_option("study", *file, "The study (.mrcstudy)")->required();
    command->callback([&context, file] {
        context.action = [&context, file] {
            study::StudyDatabase db(*file);
            const auto current = db.currentAnswers();
            json progress = json::array();
            for (const auto& p : db.plan().participants)
                for (const auto& v : p.visits) {
                    const auto pr = study::progressOf(db.plan(), db.questionnaires(), current, p.id, v.room);
                    progress.push_back({{"participant", p.id}, {"room", v.room}, {"answered", pr.answered}, {"expected", pr.expected}});
                    if (!context.json)
                        context.out << p.id << " " << v.room << ": " << pr.answered << " of " << pr.expected << " answered\n";
                }
            if (context.json)
                context.out << json({{"plan", db.plan().toJson()}, {"progress", progress}, {"answers", db.answerCount()},
                                     {"sessions", db.sessions().size()}})
                                   .dump(2)
                            << "\n";
            return 0;
        };
    });
}

study::AnswerKey keyFromJson(const json& j) {
    auto field = [&](const char* name, bool required) -> std::string {
        if (!j.contains(name) || j[name].is_null()) {
            if (required) throw ParameterError(std::string("the answer has no \"") + name + "\"");
            return {};
        }
        if (!j[name].is_string()) throw ParameterError(std::string("\"") + name + "\" must be a string");
        return j[name].get<std::string>();
    };
    return {field("participant", true), field("room", true), field("condition", false), field("questionnaire", true), field("item", true)};
}

void addAnswer(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand("answer", "Store one answer (a changed answer keeps the earlier value as history)");
    struct Arguments {
        std::string file;
        study::AnswerKey key;
        double value = 0;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("study", a->file, "The study (.mrcstudy)")->required();
    command->add_option("--participant", a->key.participant, "Participant id")->required();
    command->add_option("--room", a->key.room, "Room")->required();
    command->add_option("--condition", a->key.condition, "Condition (for items rated per reconstruction)");
    command->add_option("--questionnaire", a->key.questionnaire, "Questionnaire id")->required();
    command->add_option("--item", a->key.item, "Item id")->required();
    command->add_option("--value", a->value, "The rating, on the questionnaire's scale")->required();
    command->callback([&context, a] {
        context.action = [&context, a] {
            study::StudyDatabase db(a->file);
            const study::Answer saved = db.record(a->key, a->value, "cli");
            if (context.json) context.out << answerJson(saved).dump() << "\n";
            else context.out << "saved answer " << saved.id << (saved.replaces ? " (replacing " + std::to_string(saved.replaces) + ")" : "") << "\n";
            return 0;
        };
    });
}

void addRecord(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand(
        "record", "Store answers from standard input, one JSON object a line ({\"participant\", \"room\", \"condition\", \"questionnaire\", "
                  "\"item\", \"value\"}); each is acknowledged on standard output once it is on disk");
    struct Arguments {
        std::string file, device = "cli";
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("study", a->file, "The study (.mrcstudy)")->required();
    command->add_option("--device", a->device, "What entered the answers (recorded with each)")->capture_default_str();
    command->callback([&context, a] {
        context.action = [&context, a] {
            study::StudyDatabase db(a->file);
            int failures = 0;
            std::string line;
            for (std::uint64_t number = 1; std::getline(std::cin, line); ++number) {
                if (line.empty()) continue;
                try {
                    json j;
                    try {
                        j = json::parse(line);
                    } catch (const json::parse_error& e) {
                        throw ParameterError(std::string("not JSON: ") + e.what());
                    }
                    if (!j.is_object() || !j.contains("value") || !j["value"].is_number()) throw ParameterError("the answer needs a numeric \"value\"");
                    const study::Answer saved = db.record(keyFromJson(j), j["value"].get<double>(), a->device);
                    context.out << answerJson(saved).dump() << "\n" << std::flush;
                } catch (const Error& e) {
                    ++failures;
                    context.out << json({{"error", e.what()}, {"line", number}}).dump() << "\n" << std::flush;
                    context.err << "mrcompare: error: standard input line " << number << ": " << e.what() << " (not stored)\n";
                }
            }
            return failures ? 1 : 0;
        };
    });
}

void addExport(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand("export", "Tidy CSV of the answers, scores and headset sessions");
    struct Arguments {
        std::string file, csv;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("study", a->file, "The study (.mrcstudy)")->required();
    command->add_option("--csv", a->csv, "The folder to write the CSV files into")->required();
    command->callback([&context, a] {
        context.action = [&context, a] {
            study::StudyDatabase db(a->file);
            const auto files = study::exportCsv(db, a->csv);
            if (context.json) context.out << json({{"files", files}}).dump(2) << "\n";
            else
                for (const auto& f : files) context.out << "wrote " << f << "\n";
            return 0;
        };
    });
}

}  // namespace

void addStudyCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("study", "The user study: plan, answers, their export and the ordinal model (docs/study.md)");
    command->require_subcommand(1);
    addPlan(*command, context);
    addShow(*command, context);
    addAnswer(*command, context);
    addRecord(*command, context);
    addExport(*command, context);
    addStudyFitCommand(*command, context);
    addStudyReportCommands(*command, context);
}

}  // namespace mrc::cli
