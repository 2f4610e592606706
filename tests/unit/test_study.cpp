// The study's plan, questionnaires, scores, database and export (core/include/mrc/study).
#include "test_helpers.h"

#include "mrc/cli/cli.h"
#include "mrc/study/database.h"
#include "mrc/study/design.h"
#include "mrc/study/export.h"
#include "mrc/study/progress.h"
#include "mrc/study/questionnaire.h"
#include "mrc/study/scoring.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/stat.h>

namespace mrc::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(StudyDesign, WilliamsFiveConditionsAreThePublishedSequences) {
    const std::vector<std::string> expected = {"ABECD", "EDACB", "CDBEA", "BACED", "EADBC", "DCEBA", "BCADE", "AEBDC", "DECAB", "CBDAE"};
    const auto rows = williamsSequences(5);
    ASSERT_EQ(rows.size(), expected.size());
    for (std::size_t p = 0; p < rows.size(); ++p) EXPECT_EQ(letters(rows[p]), expected[p]) << "participant " << p;
}

TEST(StudyDesign, WilliamsIsBalancedForPositionAndCarryOver) {
    for (int n = 3; n <= 8; ++n) {
        const auto rows = williamsSequences(n);
        EXPECT_EQ(rows.size(), static_cast<std::size_t>(n % 2 ? 2 * n : n)) << n;
        const Balance b = balanceOf(rows, n);
        EXPECT_TRUE(b.positions_balanced()) << n;
        EXPECT_TRUE(b.carryover_balanced()) << n;
        EXPECT_EQ(b.carryover_counts[0][1], n % 2 ? 2 : 1) << n;
        for (const Order& row : rows) EXPECT_EQ(std::set<int>(row.begin(), row.end()).size(), static_cast<std::size_t>(n));
    }
}

TEST(StudyDesign, LatinSquareHasEveryConditionOnceInEachPosition) {
    for (int n = 3; n <= 8; ++n) {
        const Balance b = balanceOf(latinSquare(n), n);
        EXPECT_TRUE(b.positions_balanced()) << n;
        EXPECT_EQ(b.position_counts[n - 1][0], 1) << n;
    }
    // The cyclic square is not carry-over balanced for n > 2 (B always follows A): the check can fail.
    EXPECT_FALSE(balanceOf(latinSquare(4), 4).carryover_balanced());
    EXPECT_FALSE(balanceOf({{0, 1, 2}, {0, 2, 1}}, 3).positions_balanced());
}

TEST(StudyDesign, ParticipantsCycleThroughTheSequencesAndRoomsAlternate) {
    EXPECT_EQ(letters(conditionOrder(Design::Williams, 5, 11)), "EDACB");  // 11 mod 10 = 1
    EXPECT_EQ(roomOrder(2, 0), (Order{0, 1}));
    EXPECT_EQ(roomOrder(2, 1), (Order{1, 0}));
    EXPECT_THROW(latinSquare(0), ParameterError);
    EXPECT_THROW(designFromName("random"), ParameterError);
}

TEST(StudyQuestionnaires, EveryBuiltInOneHasItsItemsScalesAndThreeLanguages) {
    const std::map<std::string, std::tuple<std::size_t, double, double, Rated>> expected = {
        {"visual_consistency", {8, 1, 7, Rated::PerReconstruction}}, {"alignment", {4, 1, 5, Rated::PerReconstruction}},
        {"nasa_tlx", {6, 0, 10, Rated::PerRoom}},  {"nasa_tlx_weights", {15, 1, 2, Rated::PerRoom}},
        {"ssq", {16, 0, 3, Rated::PerRoom}},       {"umux_lite", {2, 1, 5, Rated::PerRoom}}};
    for (const std::string& id : builtinQuestionnaireIds()) {
        const Questionnaire q = builtinQuestionnaire(id);
        const auto& [items, min, max, rated] = expected.at(id);
        EXPECT_EQ(q.items.size(), items) << id;
        EXPECT_EQ(q.scale.min, min) << id;
        EXPECT_EQ(q.scale.max, max) << id;
        EXPECT_EQ(q.rated, rated) << id;
        auto all_languages = [&](const Text& t, const std::string& where) {
            for (const char* language : {"en", "de", "zh_CN"})
                EXPECT_FALSE(t.by_language.count(language) == 0 || t.by_language.at(language).empty()) << id << " " << where << " " << language;
        };
        all_languages(q.title, "title");
        for (const auto& [value, text] : q.anchors) all_languages(text, "anchor");
        for (const Item& item : q.items) {
            all_languages(item.text, item.id);
            for (const auto& [value, text] : q.anchorsFor(item)) all_languages(text, item.id + " anchor");
        }
    }
    EXPECT_EQ(builtinQuestionnaire("nasa_tlx", "standard").scale.max, 100);
    EXPECT_EQ(builtinQuestionnaire("nasa_tlx", "standard").scale.points(), 21);
    EXPECT_EQ(builtinQuestionnaire("umux_lite", "standard").scale.max, 7);
    EXPECT_EQ(builtinQuestionnaire("visual_consistency").scale.display_offset, -4);
    EXPECT_EQ(builtinQuestionnaire("nasa_tlx").anchorsFor(*builtinQuestionnaire("nasa_tlx").item("performance")).at(0).in("de"), "perfekt");
    EXPECT_THROW(builtinQuestionnaire("nasa_tlx", "huge"), ParameterError);
    EXPECT_THROW(builtinQuestionnaire("sus"), ParameterError);
    EXPECT_THROW(parseQuestionnaire(R"({"schema": "mrcompare.questionnaire/1", "id": "x", "rated": "per_room", "title": {"en": "x"},
        "scale": {"min": 1, "max": 5}, "items": [{"id": "a", "text": {"de": "nur deutsch"}}]})", "x.json"), FileError);
}

TEST(StudyScoring, TlxSsqAndUmuxLiteFollowTheirPublishedFormulas) {
    const Questionnaire tlx = builtinQuestionnaire("nasa_tlx");  // 0-10
    std::map<std::string, double> r = {{"mental", 7}, {"physical", 2}, {"temporal", 5}, {"performance", 3}, {"effort", 6}, {"frustration", 1}};
    auto scores = scoreQuestionnaire(tlx, r);
    ASSERT_FALSE(scores.empty());
    EXPECT_NEAR(scores[0].value, (70 + 20 + 50 + 30 + 60 + 10) / 6.0, 1e-12);
    const Questionnaire weights_q = builtinQuestionnaire("nasa_tlx_weights");
    std::map<std::string, double> w;
    for (const Item& pair : weights_q.items) w[pair.id] = pair.pair[0] == "mental" ? 1 : 2;  // mental wins all 5 of its pairs
    scores = scoreQuestionnaire(tlx, r, &w, &weights_q);
    double weighted = -1, weight_mental = -1;
    for (const Score& s : scores) {
        if (s.name == "weighted_tlx") weighted = s.value;
        if (s.name == "weight_mental") weight_mental = s.value;
    }
    EXPECT_EQ(weight_mental, 5);
    // Second of each other pair wins: physical 0, temporal 1, performance 2, effort 3, frustration 4.
    EXPECT_NEAR(weighted, (5 * 70 + 0 * 20 + 1 * 50 + 2 * 30 + 3 * 60 + 4 * 10) / 15.0, 1e-12);
    r.erase("effort");
    EXPECT_TRUE(scoreQuestionnaire(tlx, r).empty()) << "no score from part of a questionnaire";

    const Questionnaire ssq = builtinQuestionnaire("ssq");
    std::map<std::string, double> worst;
    for (const Item& item : ssq.items) worst[item.id] = 3;
    scores = scoreQuestionnaire(ssq, worst);
    ASSERT_EQ(scores.size(), 4u);
    EXPECT_NEAR(scores[3].value, 235.62, 1e-9);
    EXPECT_NEAR(scores[0].value, 21 * 9.54, 1e-9);

    const auto umux = scoreQuestionnaire(builtinQuestionnaire("umux_lite", "standard"), {{"capabilities", 6}, {"ease_of_use", 7}});
    ASSERT_EQ(umux.size(), 2u);
    EXPECT_NEAR(umux[0].value, (6 + 7 - 2) * 100.0 / 12.0, 1e-12);
    EXPECT_EQ(umux[1].name, "sus_equivalent");
    EXPECT_EQ(scoreQuestionnaire(builtinQuestionnaire("umux_lite"), {{"capabilities", 5}, {"ease_of_use", 5}})[0].value, 100);
}

// A room: a project with one asset per condition (files that exist), as the studio saves it.
std::string writeRoom(const std::string& folder, const std::string& room, const std::vector<std::string>& files) {
    json assets = json::array();
    for (const auto& f : files) {
        const std::string path = folder + "/" + f;
        test::writeText(path, "ply\n");
        assets.push_back({{"path", path}});
    }
    const std::string project = folder + "/" + room + ".mrcproj";
    test::writeText(project, json({{"schema", "mrcompare.project/1"}, {"assets", assets}}).dump());
    return project;
}

PlanRequest twoRooms(const std::string& dir) {
    PlanRequest request;
    request.conditions = {"splatfacto", "mcmc", "scaniverse"};
    request.rooms = {{"lab", writeRoom(dir, "lab", {"lab_splatfacto.ply", "lab-mcmc.ply", "Lab Scaniverse.spz", "lab_scan.ply"}), {}},
                     {"office", writeRoom(dir, "office", {"o_splatfacto.ply", "o_mcmc.ply", "o_scaniverse.ply"}), {}}};
    request.participants = 3;
    request.design = "williams";
    return request;
}

TEST(StudyPlan, AssetsAreFoundByFileNameAndMistakesAreNamed) {
    const std::string dir = test::tempDir("study_plan");
    PlanRequest request = twoRooms(dir);
    const StudyPlan plan = makePlan(request);
    EXPECT_EQ(plan.rooms[0].assets.at("scaniverse"), dir + "/Lab Scaniverse.spz");
    EXPECT_EQ(plan.participants.size(), 3u);
    EXPECT_EQ(plan.participants[1].visits[0].room, "office");
    EXPECT_EQ(plan.participants[1].visits[0].conditions, (std::vector<std::string>{"splatfacto", "scaniverse", "mcmc"}));  // (1, 2, 0) reversed
    const StudyPlan back = StudyPlan::fromJson(plan.toJson(), "x");
    EXPECT_EQ(back.toJson(), plan.toJson());

    PlanRequest ambiguous = request;
    ambiguous.conditions.push_back("lab");
    try {
        makePlan(ambiguous);
        FAIL() << "an ambiguous condition was accepted";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("several assets"), std::string::npos) << e.what();
    }
    PlanRequest missing = request;
    missing.rooms[1].assets["mcmc"] = dir + "/gone.ply";
    try {
        makePlan(missing);
        FAIL() << "a missing asset was accepted";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("gone.ply"), std::string::npos) << e.what();
    }
    PlanRequest named = request;
    named.participant_ids = {"P01", "Jane Doe"};
    EXPECT_THROW(makePlan(named), ParameterError);
    fs::remove(dir + "/o_mcmc.ply");
    try {
        makePlan(request);
        FAIL() << "a project whose asset file is gone was accepted";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("o_mcmc.ply"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
    }
}

TEST(StudyPlan, AnOrderFileGivesTheOrders) {
    const std::string dir = test::tempDir("study_order_file");
    test::writeText(dir + "/orders.csv", "participant,room,conditions\nS1,b,CAB\nS1,a,x y z\n# late\nS2,a,z;x;y\nS2,b,BAC\n");
    PlanRequest request;
    request.conditions = {"x", "y", "z"};
    request.rooms = {{"a", "", {}}, {"b", "", {}}};
    request.order_file = dir + "/orders.csv";
    const StudyPlan plan = makePlan(request);
    EXPECT_EQ(plan.design, "order_file");
    ASSERT_EQ(plan.participants.size(), 2u);
    EXPECT_EQ(plan.participants[0].visits[0].room, "b");
    EXPECT_EQ(plan.participants[0].visits[0].conditions, (std::vector<std::string>{"z", "x", "y"}));
    EXPECT_EQ(plan.participants[1].visits[0].conditions, (std::vector<std::string>{"z", "x", "y"}));
    test::writeText(dir + "/bad.csv", "S1,a,x y w\n");
    request.order_file = dir + "/bad.csv";
    try {
        makePlan(request);
        FAIL();
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
    }
    test::writeText(dir + "/short.csv", "S1,a,x y\nS1,b,x y z\n");
    request.order_file = dir + "/short.csv";
    EXPECT_THROW(makePlan(request), ParameterError);
}

TEST(StudyDatabase, AnswersKeepTheirHistoryAndBadAnswersWriteNothing) {
    const std::string dir = test::tempDir("study_db");
    const std::string file = dir + "/s.mrcstudy";
    StudyDatabase::create(file, makePlan(twoRooms(dir)));
    struct stat info {};
    ASSERT_EQ(::stat(file.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0600u) << "study files are the user's alone";
    StudyDatabase db(file);
    const Answer first = db.record({"P01", "lab", "mcmc", "visual_consistency", "depth"}, 5, "console");
    const Answer second = db.record({"P01", "lab", "mcmc", "visual_consistency", "depth"}, 3, "headset");
    EXPECT_EQ(second.replaces, first.id);
    db.record({"P01", "lab", "", "ssq", "nausea"}, 2, "headset");
    const auto current = db.currentAnswers("P01", "lab");
    ASSERT_EQ(current.size(), 2u);
    EXPECT_EQ(current[0].value, 3);
    EXPECT_EQ(current[0].device, "headset");
    EXPECT_EQ(db.allAnswers().size(), 3u);

    const std::vector<std::pair<AnswerKey, double>> bad = {
        {{"P09", "lab", "mcmc", "visual_consistency", "depth"}, 4},    // unknown participant
        {{"P01", "kitchen", "mcmc", "visual_consistency", "depth"}, 4},  // unknown room
        {{"P01", "lab", "nerfacto", "visual_consistency", "depth"}, 4},  // condition not in the plan
        {{"P01", "lab", "mcmc", "visual_consistency", "depth"}, 8},      // off the scale
        {{"P01", "lab", "mcmc", "visual_consistency", "depth"}, 4.5},    // between points
        {{"P01", "lab", "mcmc", "visual_consistency", "depth"}, std::nan("")},
        {{"P01", "lab", "", "visual_consistency", "depth"}, 4},          // per reconstruction without one
        {{"P01", "lab", "mcmc", "ssq", "nausea"}, 1},                    // per room with one
        {{"P01", "lab", "mcmc", "visual_consistency", "smell"}, 4},      // unknown item
        {{"P01", "lab", "", "sus", "q1"}, 4},                            // unknown questionnaire
    };
    for (const auto& [key, value] : bad) {
        EXPECT_THROW(db.record(key, value, "console"), ParameterError) << key.participant << " " << key.room << " " << key.condition << " " << value;
        EXPECT_FALSE(db.answerProblem(key, value).empty());
    }
    EXPECT_EQ(db.answerCount(), 3) << "a refused answer wrote nothing";

    // A second connection (the other process) sees the answers and writes its own.
    StudyDatabase other(file);
    other.record({"P02", "office", "", "umux_lite", "capabilities"}, 4, "headset");
    EXPECT_EQ(db.currentAnswers().size(), 3u);

    // The plan can grow, but never lose what has answers; a study with answers is never replaced.
    StudyPlan grown = db.plan();
    grown.participants.push_back({"P04", grown.participants[0].visits});
    db.replacePlan(grown);
    EXPECT_TRUE(other.refreshPlan());
    EXPECT_NO_THROW(other.record({"P04", "lab", "", "ssq", "nausea"}, 0, "headset"));
    StudyPlan shrunk = db.plan();
    shrunk.participants.erase(shrunk.participants.begin());
    EXPECT_THROW(db.replacePlan(shrunk), ParameterError);
    EXPECT_THROW(StudyDatabase::create(file, makePlan(twoRooms(test::tempDir("study_db_other")))), FileError);
    EXPECT_EQ(StudyDatabase(file).answerCount(), 5);

    // Not a study: named, refused.
    test::writeText(dir + "/not.mrcstudy", "hello");
    try {
        StudyDatabase not_a_study(dir + "/not.mrcstudy");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("not.mrcstudy"), std::string::npos) << e.what();
    }
    EXPECT_THROW(StudyDatabase(dir + "/absent.mrcstudy"), FileError);
}

TEST(StudyDatabase, ProgressNamesWhatIsStillUnanswered) {
    const std::string dir = test::tempDir("study_progress");
    const std::string file = dir + "/s.mrcstudy";
    StudyDatabase::create(file, makePlan(twoRooms(dir)));
    StudyDatabase db(file);
    Progress p = progressOf(db.plan(), db.questionnaires(), db.currentAnswers(), "P01", "lab");
    EXPECT_EQ(p.expected, (8 + 4) * 3 + 6 + 16 + 2);
    EXPECT_EQ(p.answered, 0);
    db.record(p.missing.front(), 4, "console");
    p = progressOf(db.plan(), db.questionnaires(), db.currentAnswers(), "P01", "lab");
    EXPECT_EQ(p.answered, 1);
    EXPECT_EQ(p.missing.front().condition, db.plan().participants[0].visit("lab")->conditions[1]);
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> fields;
        std::string field;
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) {
                fields.push_back(field);
                field.clear();
            } else field.push_back(c);
        }
        fields.push_back(field);
        rows.push_back(fields);
    }
    return rows;
}

TEST(StudyExport, CsvHoldsEveryCurrentAnswerTheHistoryAndScores) {
    const std::string dir = test::tempDir("study_export");
    const std::string file = dir + "/s.mrcstudy";
    StudyDatabase::create(file, makePlan(twoRooms(dir)));
    StudyDatabase db(file);
    db.record({"P01", "lab", "mcmc", "alignment", "rotation_misalignment"}, 2, "console");
    db.record({"P01", "lab", "mcmc", "alignment", "rotation_misalignment"}, 1, "console");
    for (const Item& item : db.questionnaire("ssq")->items) db.record({"P01", "lab", "", "ssq", item.id}, 1, "headset");
    const auto files = exportCsv(db, dir + "/csv");
    EXPECT_EQ(files.size(), 6u);
    const auto answers = readCsv(dir + "/csv/answers.csv");
    ASSERT_EQ(answers.size(), 1u + 1 + 16);
    EXPECT_EQ(answers[0][0], "participant");
    EXPECT_EQ(answers[1][3], "mcmc");
    EXPECT_EQ(answers[1][4], "2");  // mcmc is P01's second condition in lab (ABC)
    EXPECT_EQ(answers[1][8], "1");
    EXPECT_EQ(answers[1][14], "1");  // one earlier value
    EXPECT_EQ(readCsv(dir + "/csv/answer_history.csv").size(), 1u + 2 + 16);
    const auto scores = readCsv(dir + "/csv/scores.csv");
    ASSERT_EQ(scores.size(), 5u);
    EXPECT_EQ(scores[4][5], "ssq_total");
    EXPECT_NEAR(std::stod(scores[4][6]), (7 + 7 + 7) * 3.74, 1e-9);
    EXPECT_EQ(csvField("a,\"b\""), "\"a,\"\"b\"\"\"");
}

TEST(StudyCli, PlanPrintsEachParticipantsOrderAsJson) {
    const std::string dir = test::tempDir("study_cli");
    const PlanRequest rooms = twoRooms(dir);
    std::ostringstream out, err;
    const std::string rooms_arg = "lab=" + rooms.rooms[0].project + ",office=" + rooms.rooms[1].project;
    const std::string out_file = dir + "/cli.mrcstudy";
    const char* argv[] = {"mrcompare", "--json", "study", "plan", "--conditions", "splatfacto,mcmc,scaniverse", "--rooms", rooms_arg.c_str(),
                          "--participants", "4", "--design", "latin", "--out", out_file.c_str()};
    ASSERT_EQ(cli::run(14, argv, out, err), 0) << err.str();
    const json plan = json::parse(out.str());
    ASSERT_EQ(plan["participants"].size(), 4u);
    EXPECT_EQ(plan["participants"][3]["rooms"][0]["room"], "office");
    EXPECT_EQ(plan["participants"][3]["rooms"][0]["conditions"], json({"splatfacto", "mcmc", "scaniverse"}));  // 3 mod 3 = 0
    EXPECT_EQ(plan["participants"][1]["rooms"][1]["conditions"], json({"mcmc", "scaniverse", "splatfacto"}));
    EXPECT_TRUE(fs::exists(out_file));
    std::ostringstream out2, err2;
    const char* bad[] = {"mrcompare", "study", "plan", "--conditions", "a,b", "--rooms", "r", "--participants", "2", "--design", "random"};
    EXPECT_NE(cli::run(11, bad, out2, err2), 0);
    EXPECT_NE(err2.str().find("unknown study design 'random'"), std::string::npos) << err2.str();
}

}  // namespace
}  // namespace mrc::study
