#include "mrc/study/database.h"

#include "mrc/util/error.h"

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <set>
#include <sys/stat.h>
#include <unistd.h>

namespace mrc::study {

namespace fs = std::filesystem;

std::string utcNow() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[64];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min,
                  utc.tm_sec, ms);
    return text;
}

namespace {

// Version 1 of the schema; docs/study.md explains each table.
constexpr const char* kSchema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE questionnaires(id TEXT PRIMARY KEY, variant TEXT NOT NULL, rated TEXT NOT NULL, definition TEXT NOT NULL);
CREATE TABLE answers(
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  participant TEXT NOT NULL,
  room TEXT NOT NULL,
  condition TEXT NOT NULL,          -- '' for items rated once per room
  questionnaire TEXT NOT NULL,
  item TEXT NOT NULL,
  value REAL NOT NULL,
  entered_at TEXT NOT NULL,         -- UTC ISO 8601
  device TEXT NOT NULL,             -- console | headset | cli
  replaces INTEGER REFERENCES answers(id)
);
CREATE INDEX answers_key ON answers(participant, room, condition, questionnaire, item);
CREATE UNIQUE INDEX answers_one_successor ON answers(replaces) WHERE replaces IS NOT NULL;
CREATE VIEW current_answers AS
  SELECT * FROM answers a WHERE NOT EXISTS (SELECT 1 FROM answers b WHERE b.replaces = a.id);
CREATE TABLE sessions(
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  participant TEXT NOT NULL, room TEXT NOT NULL,
  log_path TEXT NOT NULL, started_at TEXT NOT NULL, ended_at TEXT, ended_reason TEXT
);
)sql";

class Statement {
public:
    Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path) {
        if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail("prepare");
    }
    ~Statement() { sqlite3_finalize(stmt_); }
    Statement& bind(int index, const std::string& text) {
        sqlite3_bind_text(stmt_, index, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
        return *this;
    }
    Statement& bind(int index, double value) {
        sqlite3_bind_double(stmt_, index, value);
        return *this;
    }
    Statement& bind(int index, std::int64_t value) {
        sqlite3_bind_int64(stmt_, index, value);
        return *this;
    }
    Statement& bindNull(int index) {
        sqlite3_bind_null(stmt_, index);
        return *this;
    }
    void reset() {  // to run again with new bindings
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }
    bool step() {  // true: a row
        const int rc = sqlite3_step(stmt_);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        fail("step");
        return false;
    }
    std::string text(int column) const {
        const auto* t = sqlite3_column_text(stmt_, column);
        return t ? reinterpret_cast<const char*>(t) : "";
    }
    double real(int column) const { return sqlite3_column_double(stmt_, column); }
    std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }

private:
    [[noreturn]] void fail(const char* what) { throw FileError(path_, std::string("database ") + what + " failed: " + sqlite3_errmsg(db_)); }
    sqlite3* db_;
    sqlite3_stmt* stmt_ = nullptr;
    std::string path_;
};

void exec(sqlite3* db, const std::string& sql, const std::string& path) {
    char* message = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
        const std::string text = message ? message : sqlite3_errmsg(db);
        sqlite3_free(message);
        throw FileError(path, "database: " + text);
    }
}

sqlite3* openDatabase(const std::string& path, int flags) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
        const std::string message = db ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        throw FileError(path, "cannot open the study database: " + message);
    }
    sqlite3_extended_result_codes(db, 1);
    sqlite3_busy_timeout(db, 15000);  // the other process's transaction is one answer long
    return db;
}

// The same transaction discipline everywhere: BEGIN IMMEDIATE takes the write lock up front, so
// two writers queue instead of failing half-way.
struct Transaction {
    Transaction(sqlite3* db, const std::string& path) : db_(db), path_(path) { exec(db, "BEGIN IMMEDIATE", path); }
    ~Transaction() {
        if (!done_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
    void commit() {
        exec(db_, "COMMIT", path_);
        done_ = true;
    }
    sqlite3* db_;
    std::string path_;
    bool done_ = false;
};

void writeQuestionnaires(sqlite3* db, const StudyPlan& plan, const std::string& path) {
    exec(db, "DELETE FROM questionnaires", path);
    for (const auto& choice : plan.questionnaires) {
        const Questionnaire q = builtinQuestionnaire(choice.id, choice.variant);
        Statement(db, "INSERT INTO questionnaires(id, variant, rated, definition) VALUES (?, ?, ?, ?)", path)
            .bind(1, q.id)
            .bind(2, q.variant)
            .bind(3, ratedName(q.rated))
            .bind(4, q.source_json)
            .step();
    }
}

void setMeta(sqlite3* db, const std::string& key, const std::string& value, const std::string& path) {
    Statement(db, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)", path).bind(1, key).bind(2, value).step();
}

}  // namespace

void StudyDatabase::create(const std::string& path, const StudyPlan& plan) {
    const auto problems = planProblems(plan);
    if (!problems.empty()) {
        std::string message = "the study plan cannot be used:";
        for (const auto& p : problems) message += "\n  - " + p;
        throw ParameterError(message);
    }
    if (fs::exists(path)) {
        std::int64_t answers = 0;
        try {
            StudyDatabase existing(path);
            answers = existing.answerCount();
        } catch (const FileError&) {
            throw FileError(path, "exists and is not a study; not replaced");
        }
        if (answers > 0)
            throw FileError(path, "is a study with " + std::to_string(answers) + (answers == 1 ? " answer" : " answers") +
                                      "; it is never replaced (edit its plan in the studio, or plan into a new file)");
    }
    const fs::path target = fs::absolute(path);
    std::string temporary_name = ".";  // appended piecewise: GCC 12 warns falsely on "." + string
    temporary_name += target.filename().string();
    temporary_name += ".tmp-" + std::to_string(::getpid());
    const fs::path temporary = target.parent_path() / temporary_name;
    fs::remove(temporary);
    const int fd = ::open(temporary.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0600);  // owner-only from the start
    if (fd < 0) throw FileError(target.string(), "cannot create the study file in its folder");
    ::close(fd);
    try {
        sqlite3* db = openDatabase(temporary.string(), SQLITE_OPEN_READWRITE);
        try {
            exec(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL;", path);
            Transaction t(db, path);
            exec(db, kSchema, path);
            setMeta(db, "schema", "mrcompare.study/1", path);
            setMeta(db, "created_at", utcNow(), path);
            setMeta(db, "plan", plan.toJson().dump(), path);
            setMeta(db, "plan_revision", "1", path);
            writeQuestionnaires(db, plan, path);
            t.commit();
        } catch (...) {
            sqlite3_close(db);
            throw;
        }
        if (sqlite3_close(db) != SQLITE_OK) throw FileError(path, "cannot close the new study database");
        const int sync = ::open(temporary.c_str(), O_RDONLY);
        if (sync >= 0) {
            ::fsync(sync);
            ::close(sync);
        }
        for (const char* suffix : {"-wal", "-shm"}) fs::remove(target.string() + suffix);
        fs::rename(temporary, target);
        const int dir = ::open(target.parent_path().c_str(), O_RDONLY | O_DIRECTORY);
        if (dir >= 0) {
            ::fsync(dir);
            ::close(dir);
        }
    } catch (...) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        for (const char* suffix : {"-wal", "-shm"}) fs::remove(temporary.string() + suffix, ignored);
        throw;
    }
}

StudyDatabase::StudyDatabase(const std::string& path) : path_(path) {
    if (!fs::exists(path)) throw FileError(path, "no such study (mrcompare study plan --out makes one)");
    db_ = openDatabase(path, SQLITE_OPEN_READWRITE);
    try {
        try {
            exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL;", path);
        } catch (const FileError& e) {
            throw FileError(path, "not a study database (mrcompare.study/1): " + e.problem());
        }
        bool study = false;
        try {
            Statement s(db_, "SELECT value FROM meta WHERE key = 'schema'", path);
            study = s.step() && s.text(0) == "mrcompare.study/1";
        } catch (const FileError&) {
        }
        if (!study) throw FileError(path, "not a study database (mrcompare.study/1)");
        loadPlan();
    } catch (...) {
        sqlite3_close(db_);
        throw;
    }
}

StudyDatabase::~StudyDatabase() { sqlite3_close(db_); }

void StudyDatabase::loadPlan() {
    Statement s(db_, "SELECT (SELECT value FROM meta WHERE key = 'plan'), (SELECT value FROM meta WHERE key = 'plan_revision')", path_);
    s.step();
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(s.text(0));
    } catch (const nlohmann::json::parse_error&) {
        throw FileError(path_, "the study's plan is not valid JSON");
    }
    plan_ = StudyPlan::fromJson(doc, path_ + " (plan)");
    plan_revision_ = std::atoll(s.text(1).c_str());
    questionnaires_.clear();
    Statement q(db_, "SELECT id, variant, definition FROM questionnaires", path_);
    while (q.step()) questionnaires_.push_back(parseQuestionnaire(q.text(2), path_ + " (questionnaire " + q.text(0) + ")", q.text(1)));
    // In the plan's order: the order they are asked in.
    auto rank = [&](const Questionnaire& x) {
        for (std::size_t k = 0; k < plan_.questionnaires.size(); ++k)
            if (plan_.questionnaires[k].id == x.id) return k;
        return plan_.questionnaires.size();
    };
    std::stable_sort(questionnaires_.begin(), questionnaires_.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
}

bool StudyDatabase::refreshPlan() {
    Statement s(db_, "SELECT value FROM meta WHERE key = 'plan_revision'", path_);
    if (!s.step() || std::atoll(s.text(0).c_str()) == plan_revision_) return false;
    loadPlan();
    return true;
}

const Questionnaire* StudyDatabase::questionnaire(const std::string& id) const {
    for (const Questionnaire& q : questionnaires_)
        if (q.id == id) return &q;
    return nullptr;
}

std::string StudyDatabase::answerProblem(const AnswerKey& key, double value) const {
    const Participant* participant = plan_.participant(key.participant);
    if (!participant) return "participant '" + key.participant + "' is not in the study's plan";
    if (!plan_.room(key.room)) return "room '" + key.room + "' is not in the study's plan";
    if (!participant->visit(key.room)) return "participant " + key.participant + " does not visit room " + key.room;
    const Questionnaire* q = questionnaire(key.questionnaire);
    if (!q) return "questionnaire '" + key.questionnaire + "' is not in the study's plan";
    if (!q->item(key.item)) return "questionnaire " + key.questionnaire + " has no item '" + key.item + "'";
    if (q->rated == Rated::PerRoom && !key.condition.empty())
        return key.questionnaire + " is rated once per room, not per reconstruction (no condition)";
    if (q->rated == Rated::PerReconstruction && key.condition.empty()) return key.questionnaire + " is rated per reconstruction: which condition?";
    if (!key.condition.empty() && !plan_.hasCondition(key.condition)) return "condition '" + key.condition + "' is not in the study's plan";
    if (!q->scale.contains(value)) {
        char range[96];
        std::snprintf(range, sizeof range, "%g to %g in steps of %g", q->scale.min, q->scale.max, q->scale.step);
        char shown[32];
        std::snprintf(shown, sizeof shown, "%g", value);
        return "value " + (std::isfinite(value) ? std::string(shown) : std::string("(not a number)")) + " is off the scale of " +
               key.questionnaire + " (" + range + ")";
    }
    return {};
}

Answer StudyDatabase::record(const AnswerKey& key, double value, const std::string& device) {
    return recordAll({{key, value}}, device).front();
}

std::vector<Answer> StudyDatabase::recordAll(const std::vector<std::pair<AnswerKey, double>>& answers, const std::string& device) {
    if (device.empty()) throw ParameterError("an answer needs the device that entered it");
    Transaction t(db_, path_);
    refreshPlan();  // the other process may have added a participant
    for (const auto& [key, value] : answers)
        if (const std::string problem = answerProblem(key, value); !problem.empty()) throw ParameterError(problem);
    std::vector<Answer> stored;
    stored.reserve(answers.size());
    Statement current(db_, "SELECT id FROM current_answers WHERE participant = ? AND room = ? AND condition = ? AND questionnaire = ? AND item = ?", path_);
    Statement insert(db_,
                     "INSERT INTO answers(participant, room, condition, questionnaire, item, value, entered_at, device, replaces) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                     path_);
    for (const auto& [key, value] : answers) {
        Answer answer{0, key, value, utcNow(), device, 0};
        current.reset();
        current.bind(1, key.participant).bind(2, key.room).bind(3, key.condition).bind(4, key.questionnaire).bind(5, key.item);
        if (current.step()) answer.replaces = current.integer(0);
        insert.reset();
        insert.bind(1, key.participant).bind(2, key.room).bind(3, key.condition).bind(4, key.questionnaire).bind(5, key.item);
        insert.bind(6, value).bind(7, answer.entered_at).bind(8, device);
        if (answer.replaces) insert.bind(9, answer.replaces);
        else insert.bindNull(9);
        insert.step();
        answer.id = sqlite3_last_insert_rowid(db_);
        stored.push_back(answer);
    }
    t.commit();  // synchronous FULL: on disk when this returns
    return stored;
}

namespace {

std::vector<Answer> readAnswers(Statement& s) {
    std::vector<Answer> answers;
    while (s.step()) {
        Answer a;
        a.id = s.integer(0);
        a.key = {s.text(1), s.text(2), s.text(3), s.text(4), s.text(5)};
        a.value = s.real(6);
        a.entered_at = s.text(7);
        a.device = s.text(8);
        a.replaces = s.integer(9);
        answers.push_back(a);
    }
    return answers;
}

constexpr const char* kColumns = "id, participant, room, condition, questionnaire, item, value, entered_at, device, replaces";

}  // namespace

std::vector<Answer> StudyDatabase::currentAnswers(const std::string& participant, const std::string& room) {
    const std::string sql = std::string("SELECT ") + kColumns + " FROM current_answers WHERE (?1 = '' OR participant = ?1) AND (?2 = '' OR room = ?2) ORDER BY id";
    Statement s(db_, sql.c_str(), path_);
    s.bind(1, participant).bind(2, room);
    return readAnswers(s);
}

std::vector<Answer> StudyDatabase::allAnswers() {
    const std::string sql = std::string("SELECT ") + kColumns + " FROM answers ORDER BY id";
    Statement s(db_, sql.c_str(), path_);
    return readAnswers(s);
}

std::string StudyDatabase::note(const std::string& key) {
    Statement s(db_, "SELECT value FROM meta WHERE key = ?", path_);
    s.bind(1, "note." + key);
    return s.step() ? s.text(0) : std::string();
}

void StudyDatabase::setNote(const std::string& key, const std::string& value) {
    // Kept as "note.KEY" in the meta table, apart from the database's own keys.
    if (key.empty()) throw ParameterError("'" + key + "' is not a name for a study note");
    Transaction t(db_, path_);
    setMeta(db_, "note." + key, value, path_);
    t.commit();
}

std::int64_t StudyDatabase::answerCount() {
    Statement s(db_, "SELECT COUNT(*) FROM answers", path_);
    s.step();
    return s.integer(0);
}

std::string StudyDatabase::integrityCheck() {
    std::string problems;
    Statement check(db_, "PRAGMA integrity_check", path_);
    while (check.step())
        if (check.text(0) != "ok") problems += check.text(0) + "\n";
    Statement chain(db_,
                    "SELECT a.id FROM answers a LEFT JOIN answers b ON a.replaces = b.id WHERE a.replaces IS NOT NULL AND (b.id IS NULL OR "
                    "a.participant != b.participant OR a.room != b.room OR a.condition != b.condition OR a.questionnaire != b.questionnaire "
                    "OR a.item != b.item OR b.id >= a.id)",
                    path_);
    while (chain.step()) problems += "answer " + std::to_string(chain.integer(0)) + " replaces an answer that is not its own earlier value\n";
    Statement heads(db_, "SELECT participant, room, condition, questionnaire, item, COUNT(*) FROM current_answers GROUP BY 1, 2, 3, 4, 5 HAVING COUNT(*) > 1",
                    path_);
    while (heads.step()) problems += "two current answers for " + heads.text(0) + "/" + heads.text(1) + "/" + heads.text(4) + "\n";
    return problems.empty() ? "ok" : problems;
}

std::int64_t StudyDatabase::beginSession(const std::string& participant, const std::string& room, const std::string& log_path) {
    if (!plan_.participant(participant)) throw ParameterError("participant '" + participant + "' is not in the study's plan");
    if (!plan_.room(room)) throw ParameterError("room '" + room + "' is not in the study's plan");
    Transaction t(db_, path_);
    Statement(db_, "INSERT INTO sessions(participant, room, log_path, started_at) VALUES (?, ?, ?, ?)", path_)
        .bind(1, participant)
        .bind(2, room)
        .bind(3, log_path)
        .bind(4, utcNow())
        .step();
    const std::int64_t id = sqlite3_last_insert_rowid(db_);
    t.commit();
    return id;
}

void StudyDatabase::endSession(std::int64_t session, const std::string& reason) {
    Transaction t(db_, path_);
    Statement(db_, "UPDATE sessions SET ended_at = ?, ended_reason = ? WHERE id = ?", path_).bind(1, utcNow()).bind(2, reason).bind(3, session).step();
    t.commit();
}

std::vector<SessionRecord> StudyDatabase::sessions() {
    Statement s(db_, "SELECT id, participant, room, log_path, started_at, ended_at, ended_reason FROM sessions ORDER BY id", path_);
    std::vector<SessionRecord> list;
    while (s.step()) list.push_back({s.integer(0), s.text(1), s.text(2), s.text(3), s.text(4), s.text(5), s.text(6)});
    return list;
}

void StudyDatabase::replacePlan(const StudyPlan& plan) {
    if (const auto problems = planProblems(plan); !problems.empty()) {
        std::string message = "the study plan cannot be used:";
        for (const auto& p : problems) message += "\n  - " + p;
        throw ParameterError(message);
    }
    Transaction t(db_, path_);
    std::set<std::string> questionnaire_ids;
    for (const auto& q : plan.questionnaires) questionnaire_ids.insert(q.id);
    for (const Answer& a : allAnswers()) {
        std::string lost;
        if (!plan.participant(a.key.participant)) lost = "participant " + a.key.participant;
        else if (!plan.room(a.key.room)) lost = "room " + a.key.room;
        else if (!a.key.condition.empty() && !plan.hasCondition(a.key.condition)) lost = "condition " + a.key.condition;
        else if (!questionnaire_ids.count(a.key.questionnaire)) lost = "questionnaire " + a.key.questionnaire;
        if (!lost.empty()) throw ParameterError("the new plan drops " + lost + ", which has answers; answers are never discarded");
    }
    // A questionnaire that has answers keeps its scale: its stored definition is kept as well.
    for (const auto& choice : plan.questionnaires) {
        const Questionnaire* old = questionnaire(choice.id);
        if (old && !choice.variant.empty() && old->variant != choice.variant) {
            Statement s(db_, "SELECT COUNT(*) FROM answers WHERE questionnaire = ?", path_);
            s.bind(1, choice.id).step();
            if (s.integer(0) > 0) throw ParameterError("questionnaire " + choice.id + " has answers on its " + old->variant + " scale; its scale stays");
        }
    }
    writeQuestionnaires(db_, plan, path_);
    setMeta(db_, "plan", plan.toJson().dump(), path_);
    setMeta(db_, "plan_revision", std::to_string(plan_revision_ + 1), path_);
    t.commit();
    loadPlan();
}

}  // namespace mrc::study
