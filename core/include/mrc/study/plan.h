// A study plan (schema mrcompare.study-plan/1, kept inside the study database; `mrcompare study
// plan --json` prints it): the conditions (reconstruction methods, the same in every room), the
// rooms (each a studio project whose assets are the conditions' reconstructions, registered to
// the room's scan), pseudonymous participant ids (never names), each participant's room order and
// condition order per room, and the questionnaires asked.
#pragma once

#include "mrc/study/design.h"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mrc::study {

struct Room {
    std::string id;
    std::string project;                        // absolute .mrcproj path; empty = no headset for this room
    std::map<std::string, std::string> assets;  // condition -> the asset's file, as the project names it
};

struct QuestionnaireChoice {
    std::string id;
    std::string variant;  // empty = the questionnaire's default (the paper's scale)
};

struct RoomVisit {
    std::string room;
    std::vector<std::string> conditions;  // in presentation order
};

struct Participant {
    std::string id;
    std::vector<RoomVisit> visits;  // in room order
    const RoomVisit* visit(const std::string& room) const;
};

struct StudyPlan {
    std::string name;
    std::string design = "latin";  // latin, williams, or order_file
    std::vector<std::string> conditions;
    std::vector<Room> rooms;
    std::vector<QuestionnaireChoice> questionnaires;
    // The in-headset panel also offers the per-reconstruction items (else they are the
    // experimenter's, asked aloud as in the paper).
    bool headset_rates_reconstructions = false;
    std::vector<Participant> participants;

    const Participant* participant(const std::string& id) const;
    const Room* room(const std::string& id) const;
    bool hasCondition(const std::string& id) const;

    nlohmann::json toJson() const;
    // Throws FileError naming `source` and the field for a malformed plan.
    static StudyPlan fromJson(const nlohmann::json& doc, const std::string& source);
};

// The paper's questionnaires with the paper's scales: visual consistency and alignment per
// reconstruction, NASA-TLX (0-10), SSQ and UMUX-LITE (1-5) after each room.
std::vector<QuestionnaireChoice> defaultQuestionnaires();

struct RoomRequest {
    std::string id;
    std::string project;                        // may be empty (answers from the console only)
    std::map<std::string, std::string> assets;  // condition -> file; unnamed ones are matched by file name
};

struct PlanRequest {
    std::string name = "study";
    std::vector<std::string> conditions;
    std::vector<RoomRequest> rooms;
    int participants = 0;                      // P01, P02, ... when no ids are given
    std::vector<std::string> participant_ids;  // pseudonyms
    std::string design = "latin";              // latin | williams
    std::string order_file;                    // CSV participant,room,conditions; replaces the design
    std::vector<QuestionnaireChoice> questionnaires = defaultQuestionnaires();
    bool headset_rates_reconstructions = false;
};

// Builds and checks a plan; throws ParameterError / FileError with every problem it found.
StudyPlan makePlan(const PlanRequest& request);

// Every reason the plan cannot be run, one line each (empty: fine): ids, orders that are not a
// permutation of the conditions, unknown questionnaires, and, with check_files, projects and
// asset files that are missing or do not belong to their project.
std::vector<std::string> planProblems(const StudyPlan& plan, bool check_files = true);

// A participant id is a pseudonym: 1-32 of A-Z a-z 0-9 _ - (no spaces, so no "First Last").
bool validParticipantId(const std::string& id);

// The asset of `room`'s project whose file name matches `condition` (its stem contains the
// condition's name, case and '-', '_', ' ' ignored); throws ParameterError when none or several do.
std::string matchAsset(const std::string& project, const std::string& condition);

// A studio project file parsed (docs/project-file.md); throws FileError naming it when it is not
// JSON or not a project (schema mrcompare.project/1 with assets).
nlohmann::json readProjectDocument(const std::string& project);

// Each asset of a parsed project, in order: its path as the project names it, and where it is found
// (its relative_path against the project's folder, when that file exists there).
std::vector<std::pair<std::string, std::string>> projectAssetFiles(const nlohmann::json& doc, const std::string& project);

// Two names of one asset file: the same file on disk, or (absent) the same normalised path.
bool sameAssetFile(const std::string& a, const std::string& b);

}  // namespace mrc::study
