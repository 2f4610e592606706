// The study database: one SQLite file per study (.mrcstudy), owner-only, WAL journal with
// synchronous FULL, one transaction per answer, so that an answer reported as saved survives a
// kill -9 or power loss of either writer (the studio's console and the headset process write the
// same file). docs/study.md has the schema.
//
// Answers are never overwritten: a changed answer is a new row that names the one it replaces,
// so every earlier value stays as history; the current answer of a (participant, room,
// condition, questionnaire, item) is the one nothing replaces.
#pragma once

#include "mrc/study/plan.h"
#include "mrc/study/questionnaire.h"

#include <cstdint>
#include <memory>
#include <utility>
#include <string>
#include <vector>

struct sqlite3;

namespace mrc::study {

struct AnswerKey {
    std::string participant, room;
    std::string condition;  // empty for an item rated once per room
    std::string questionnaire, item;
};

struct Answer {
    std::int64_t id = 0;
    AnswerKey key;
    double value = 0;
    std::string entered_at;    // UTC, ISO 8601 with milliseconds
    std::string device;        // "console", "headset", "cli"
    std::int64_t replaces = 0; // the answer this one changed (0: the first)
};

// A headset session of a participant in a room; its log is joined to the answers on export.
struct SessionRecord {
    std::int64_t id = 0;
    std::string participant, room, log_path, started_at, ended_at, ended_reason;
};

class StudyDatabase {
public:
    // Writes a new study file holding `plan` (atomically: a temporary file renamed into place).
    // An existing study is replaced only when it holds no answers. Throws FileError / ParameterError.
    static void create(const std::string& path, const StudyPlan& plan);

    explicit StudyDatabase(const std::string& path);  // opens a study; throws FileError naming it
    ~StudyDatabase();
    StudyDatabase(const StudyDatabase&) = delete;
    StudyDatabase& operator=(const StudyDatabase&) = delete;

    const std::string& path() const { return path_; }
    const StudyPlan& plan() const { return plan_; }
    const std::vector<Questionnaire>& questionnaires() const { return questionnaires_; }
    const Questionnaire* questionnaire(const std::string& id) const;

    // Why this answer cannot be stored (empty: it can): unknown participant, room, condition,
    // questionnaire or item, a condition on a per-room item (or none on a per-reconstruction one),
    // a value off the scale.
    std::string answerProblem(const AnswerKey& key, double value) const;
    // Stores one answer in its own transaction; returns it once it is on disk. Throws
    // ParameterError (answerProblem) or FileError; nothing is written then.
    Answer record(const AnswerKey& key, double value, const std::string& device);
    // Many answers in one transaction (an import, a simulated study): all are stored or none.
    std::vector<Answer> recordAll(const std::vector<std::pair<AnswerKey, double>>& answers, const std::string& device);

    std::vector<Answer> currentAnswers(const std::string& participant = {}, const std::string& room = {});
    std::vector<Answer> allAnswers();  // every row, history included, in the order entered
    std::int64_t answerCount();        // rows, history included

    // Facts kept with the study beside its plan, by name (docs/study.md): "simulated" (the
    // simulator made the answers), "objective_measures" (JSON, measures not read from projects).
    // note() is empty for one never set; setNote() writes in its own transaction.
    std::string note(const std::string& key);
    void setNote(const std::string& key, const std::string& value);
    // SQLite's integrity check plus ours (every replaced answer exists, has the same key and is
    // replaced once); "ok" or the problems found.
    std::string integrityCheck();

    std::int64_t beginSession(const std::string& participant, const std::string& room, const std::string& log_path);
    void endSession(std::int64_t session, const std::string& reason);
    std::vector<SessionRecord> sessions();

    // A new plan for the same study (participants added, orders edited); refused when answers
    // would lose their participant, room, condition or questionnaire.
    void replacePlan(const StudyPlan& plan);
    // Reads the plan again when the other process changed it; true when it changed.
    bool refreshPlan();

private:
    void loadPlan();
    std::string path_;
    sqlite3* db_ = nullptr;
    StudyPlan plan_;
    std::int64_t plan_revision_ = -1;
    std::vector<Questionnaire> questionnaires_;
};

std::string utcNow();  // 2026-12-18T13:31:12.345Z

}  // namespace mrc::study
