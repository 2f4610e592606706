// The study in the headset (mrcompare-xr --study) against the simulator: the questionnaire
// panel's pages and layout, and a whole scripted study (two rooms, three participants) in which
// the participant answers on the panel with a scripted controller ray, switches between
// reconstructions and changes an earlier answer, the experimenter enters the rest at the console
// (the same database calls the studio's console makes), and the export equals what was entered.
#include "headset_program.h"
#include "questionnaire_panel.h"
#include "study_answers.h"
#include "study_session.h"

#include "mrc/model/transform.h"
#include "mrc/document/registration_document.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/study/database.h"
#include "mrc/study/export.h"
#include "mrc/util/error.h"

#include <QGuiApplication>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <csignal>
#include <random>
#include <set>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "xr_client.h"  // last: its X11 headers define macros Qt's headers use as names

using namespace mrc;
namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(MRC_TEST_TMP_DIR) / "study";

// Two rooms, each a project with three reconstructions (copies of the demo sample's, registered)
// and the scan; three participants, Williams orders; the headset may rate per reconstruction.
struct StudyFixture {
    std::string study, scan;
    study::StudyPlan plan;
};

// Each test its own folder: ctest runs them in parallel processes.
// tiny: the reconstructions are small point clouds (a frame in microseconds, not the sample's
// tenth of a second on a software GL), for tests that need many frames.
StudyFixture makeFixture(const std::string& name, bool tiny = false) {
    {
        StudyFixture f;
        const fs::path data = kTmp / name;
        fs::remove_all(data);
        fs::create_directories(data);
        const sample::SampleScene scene = sample::generateSampleScene();
        const auto files = sample::writeSampleScene(scene, data.string());
        f.scan = files.scan;
        study::PlanRequest request;
        request.conditions = {"splatfacto", "mcmc", "postshot"};
        for (const std::string room : {"lab", "office"}) {
            nlohmann::json assets = nlohmann::json::array();
            for (const auto& c : request.conditions) {
                const fs::path copy = data / (room + "_" + c + ".ply");
                if (tiny) {
                    std::ofstream ply(copy);
                    ply << "ply\nformat ascii 1.0\nelement vertex 400\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
                    for (int p = 0; p < 400; ++p) ply << (p % 20) * 0.2 << " " << (p / 20) * 0.1 << " -1.5\n";
                } else {
                    fs::copy_file(files.reconstruction, copy, fs::copy_options::overwrite_existing);
                }
                assets.push_back({{"path", copy.string()}, {"placement", mrc::toJson(Transform::fromMatrix(scene.reconstruction_to_scan.matrix()))}});
            }
            assets.push_back({{"path", files.scan}});
            const fs::path project = data / (room + ".mrcproj");
            std::ofstream(project) << nlohmann::json({{"schema", "mrcompare.project/1"}, {"assets", assets},
                                                      {"runs", {{{"id", 1}, {"source", 0}, {"target", 3}}}}, {"selected_run", 0}})
                                          .dump(2);
            request.rooms.push_back({room, project.string(), {}});
        }
        request.participants = 3;
        request.design = "williams";
        request.headset_rates_reconstructions = true;
        f.plan = study::makePlan(request);
        f.study = (data / "study.mrcstudy").string();
        study::StudyDatabase::create(f.study, f.plan);
        return f;
    }
}

// Writes the simulator script of a participant operating the panel: the head stands still looking
// along -z, so the panel opens 1 m ahead; each click aims the right controller's ray (its aim pose
// is the grip pitched 40 degrees down) at a panel pixel and pulls the trigger for one frame.
class PanelScript {
public:
    PanelScript() {
        panel_ = Eigen::Isometry3d(Eigen::Translation3d(kHead + Eigen::Vector3d(0, 0, -1.0)));
        keyframes_.push_back(
            {{"frame", 0}, {"head", {{"position", {kHead.x(), kHead.y(), kHead.z()}}}}, {"right", {{"grip", gripAt(QPointF(0, 0))}, {"trigger", 0.0}}}});
    }
    // At the back of the demo sample's room, looking at its far wall.
    static inline const Eigen::Vector3d kHead{2.0, 1.6, 2.8};
    void button(const char* hand, const char* name) {
        keyframes_.push_back({{"frame", frame_}, {hand, {{"buttons", {name}}}}});
        keyframes_.push_back({{"frame", frame_ + 1}, {hand, {{"buttons", nlohmann::json::array()}}}});
        frame_ += 3;
    }
    void click(const QRectF& target) {
        const nlohmann::json grip = gripAt(target.center());
        keyframes_.push_back({{"frame", frame_}, {"right", {{"grip", grip}, {"trigger", 0.0}}}});
        keyframes_.push_back({{"frame", frame_ + 1}, {"right", {{"grip", grip}, {"trigger", 1.0}}}});
        keyframes_.push_back({{"frame", frame_ + 2}, {"right", {{"grip", grip}, {"trigger", 0.0}}}});
        frame_ += 4;
    }
    void wait(int frames) { frame_ += frames; }
    std::string json(int capture_frame = -1) const {
        nlohmann::json script = {{"keyframes", keyframes_}, {"events", {{{"frame", frame_ + 2}, {"type", "request_exit"}}}}};
        if (capture_frame >= 0) script["capture"] = {capture_frame};
        return script.dump();
    }
    int frame() const { return frame_; }

private:
    nlohmann::json gripAt(const QPointF& pixel) const {
        const Eigen::Vector3d hand = kHead + Eigen::Vector3d(0.2, -0.35, -0.35);
        const Eigen::Vector3d target = xr::QuestionnairePanel::pixelInStage(panel_, pixel.x(), pixel.y());
        const Eigen::Vector3d aim_in_grip = Eigen::AngleAxisd(-0.6981, Eigen::Vector3d::UnitX()) * Eigen::Vector3d(0, 0, -1);
        const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(aim_in_grip, (target - hand).normalized());
        return {{"position", {hand.x(), hand.y(), hand.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
    }
    Eigen::Isometry3d panel_;
    nlohmann::json keyframes_ = nlohmann::json::array();
    int frame_ = 4;
};

TEST(StudyPanel, PagesFollowTheComparativeProcedure) {
    const auto vc = study::builtinQuestionnaire("visual_consistency");
    const auto tlx = study::builtinQuestionnaire("nasa_tlx");
    std::vector<xr::PanelPage> pages = {{&vc, &vc.items[0]}, {&tlx, &tlx.items[0]}, {&tlx, &tlx.items[1]}};
    xr::QuestionnairePanel panel(pages, {"x", "y"}, "en");
    panel.open(Eigen::Isometry3d(Eigen::Translation3d(0, 1.6, 0)));
    EXPECT_TRUE(panel.pose().translation().isApprox(Eigen::Vector3d(0, 1.6, -1.0)));
    auto aim = [&](const QRectF& r) {
        const Eigen::Vector3d target = xr::QuestionnairePanel::pixelInStage(panel.pose(), r.center().x(), r.center().y());
        const Eigen::Vector3d from(0.3, 1.2, -0.2);
        return panel.point(from, (target - from).normalized());
    };
    ASSERT_TRUE(aim(xr::QuestionnairePanel::valueButton(6, 7)));
    auto a = panel.click();
    EXPECT_EQ(a.kind, xr::QuestionnairePanel::Action::Answer);
    EXPECT_EQ(a.condition, "x");
    EXPECT_EQ(a.value, 7);
    panel.answered(a);
    EXPECT_EQ(panel.page(), 0u) << "a per-reconstruction page waits until every reconstruction is rated";
    aim(xr::QuestionnairePanel::letterButton(1, 2));
    a = panel.click();
    EXPECT_EQ(a.kind, xr::QuestionnairePanel::Action::Show);
    EXPECT_EQ(a.show, 1u);
    panel.setShown(1);
    aim(xr::QuestionnairePanel::valueButton(0, 7));
    a = panel.click();
    EXPECT_EQ(a.condition, "y");
    EXPECT_EQ(a.value, 1);
    panel.answered(a);
    aim(xr::QuestionnairePanel::nextButton());
    panel.click();
    EXPECT_EQ(panel.page(), 1u);
    aim(xr::QuestionnairePanel::valueButton(10, 11));
    a = panel.click();
    EXPECT_EQ(a.condition, "") << "TLX is rated once per room";
    EXPECT_EQ(a.value, 10);
    panel.answered(a);
    EXPECT_EQ(panel.page(), 2u) << "a per-room answer moves on";
    aim(xr::QuestionnairePanel::backButton());
    panel.click();
    EXPECT_EQ(panel.page(), 1u);
    EXPECT_FALSE(panel.point({0, 1.6, 0}, {0, 0, 1})) << "pointing away misses";
    EXPECT_EQ(panel.click().kind, xr::QuestionnairePanel::Action::None);
    // Reopened, the panel starts at the first page with an unanswered item.
    panel.setAnswers({{{"x", "visual_consistency", "visual_clarity"}, 7}, {{"y", "visual_consistency", "visual_clarity"}, 1}});
    panel.open(Eigen::Isometry3d(Eigen::Translation3d(0, 1.6, 0)));
    EXPECT_EQ(panel.page(), 1u);
}

TEST(StudyPanel, PagesRenderInEveryLanguage) {
    // Screenshots to look at: tmp/study/panel-<language>-<page>.png.
    fs::create_directories(kTmp);
    const auto vc = study::builtinQuestionnaire("visual_consistency");
    const auto tlx = study::builtinQuestionnaire("nasa_tlx", "standard");
    const auto weights = study::builtinQuestionnaire("nasa_tlx_weights");
    std::vector<xr::PanelPage> pages = {{&vc, &vc.items[3]}, {&tlx, &tlx.items[3]}, {&weights, &weights.items[0]}};
    for (const std::string language : {"en", "de", "zh_CN"}) {
        xr::QuestionnairePanel panel(pages, {"a", "b", "c", "d", "e"}, language);
        panel.setAnswers({{{"a", "visual_consistency", "artefacts"}, 2}, {{"c", "visual_consistency", "artefacts"}, 6}});
        panel.open(Eigen::Isometry3d(Eigen::Translation3d(0, 1.6, 0)));
        panel.setShown(2);
        for (std::size_t page = 0; page < pages.size(); ++page) {
            const QImage image = panel.render();
            ASSERT_EQ(image.width(), xr::QuestionnairePanel::kWidthPx);
            image.save(QString::fromStdString((kTmp / ("panel-" + language + "-" + std::to_string(page) + ".png")).string()));
            // Text is drawn: the item's area has light pixels on the dark panel.
            int light = 0;
            for (int y = 130; y < 310; ++y)
                for (int x = 32; x < 992; ++x) light += qGray(image.pixel(x, y)) > 180;
            EXPECT_GT(light, 300) << language << " page " << page;
            const Eigen::Vector3d target = xr::QuestionnairePanel::pixelInStage(panel.pose(), xr::QuestionnairePanel::nextButton().center().x(),
                                                                                xr::QuestionnairePanel::nextButton().center().y());
            panel.point({0, 1.6, 0}, (target - Eigen::Vector3d(0, 1.6, 0)).normalized());
            panel.click();
        }
    }
}

// Another program's write transaction on the study (the experimenter's console saving, a backup):
// the headset's saves wait for it, up to the database's busy timeout.
class StudyWriteLock {
public:
    explicit StudyWriteLock(const std::string& path) {
        if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) throw std::runtime_error(path + ": cannot open");
        sqlite3_busy_timeout(db_, 15000);
        exec("BEGIN IMMEDIATE");
    }
    ~StudyWriteLock() {
        if (held_) exec("COMMIT");
        sqlite3_close(db_);
    }
    void release() {
        exec("COMMIT");
        held_ = false;
    }

private:
    void exec(const char* sql) {
        char* error = nullptr;
        if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
            const std::string message = error ? error : "?";
            sqlite3_free(error);
            throw std::runtime_error(std::string(sql) + ": " + message);
        }
    }
    sqlite3* db_ = nullptr;
    bool held_ = true;
};

TEST(StudyAnswers, AnAnswerGivenWhileTheStudyIsLockedIsStoredOnceTheLockIsGoneWithoutWaiting) {
    const StudyFixture f = makeFixture("answers-locked", /*tiny=*/true);
    xr::StudySession study(f.study, "P01", "lab");
    xr::StudyAnswers answers(study);
    xr::QuestionnairePanel::Action answer;
    answer.kind = xr::QuestionnairePanel::Action::Answer;
    answer.condition = study.conditions()[1];
    answer.questionnaire = "visual_consistency";
    answer.item = "visual_clarity";
    answer.value = 5;
    {
        StudyWriteLock console(f.study);
        answers.save(answer);  // returns while the lock is held: the frame loop goes on
        EXPECT_TRUE(answers.busy());
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        EXPECT_FALSE(answers.poll()) << "stored while another connection held the study's write lock?";
        console.release();
        std::optional<xr::StudyAnswers::Outcome> outcome;
        for (int k = 0; k < 2000 && !outcome; ++k) {
            outcome = answers.poll();
            if (!outcome) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        ASSERT_TRUE(outcome) << "the save never finished";
        EXPECT_EQ(outcome->kind, xr::StudyAnswers::Outcome::Saved) << outcome->error;
        EXPECT_EQ(outcome->answer.item, "visual_clarity");
        EXPECT_GT(outcome->saved.id, 0);
    }
    EXPECT_FALSE(answers.busy());
    EXPECT_EQ(study::StudyDatabase(f.study).answerCount(), 1);
    answers.read();
    const auto read = answers.finish();
    ASSERT_TRUE(read);
    ASSERT_EQ(read->kind, xr::StudyAnswers::Outcome::Answers) << read->error;
    const auto it = read->answers.find({study.conditions()[1], "visual_consistency", "visual_clarity"});
    ASSERT_NE(it, read->answers.end());
    EXPECT_EQ(it->second, 5);
    EXPECT_THROW((answers.save(answer), answers.read()), std::logic_error) << "one request at a time";
    answers.finish();
}

// The participant answers on the panel while another program holds the study's write lock: the
// frame loop goes on (the old panel saved in the frame loop and stalled the headset for as long as
// the lock lasted), the answer shows as saved only once it is stored, and a second click made
// meanwhile is applied after it, in order.
TEST(StudyHeadset, TheFrameLoopGoesOnWhileTheStudyIsLocked) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const StudyFixture f = makeFixture("locked-headset", /*tiny=*/true);
    PanelScript script;
    script.button("left", "menu");
    script.wait(120);
    const int click_frame = script.frame();
    script.click(xr::QuestionnairePanel::valueButton(2, 7));  // A's visual clarity: 3
    script.wait(10);
    script.click(xr::QuestionnairePanel::letterButton(1, 3));  // show B, held until A's answer is stored
    script.click(QRectF(500, 250, 20, 20));                    // the item's text: no button (picks nothing)
    script.click(xr::QuestionnairePanel::valueButton(5, 7));   // B's visual clarity: 6
    script.wait(150);
    script.button("left", "menu");
    xrtest::SimulatorEnvironment env;
    env.dir = kTmp / "locked-headset-sim";
    env.script_json = script.json();
    env.apply();
    setenv("MRC_XR_SIM_REFRESH_HZ", "90", 1);  // paced, so the lock is taken long before the click
    const fs::path log = env.dir / "session.jsonl";
    auto read_log = [&] {
        std::ifstream in(log);
        std::vector<nlohmann::json> lines;
        for (std::string line; std::getline(in, line);) {
            auto j = nlohmann::json::parse(line, nullptr, false);
            if (!j.is_discarded()) lines.push_back(std::move(j));
        }
        return lines;
    };
    auto last_frame = [](const std::vector<nlohmann::json>& lines) {
        long long frame = -1;
        for (const auto& j : lines)
            if (j.value("kind", "") == "pose") frame = j["frame"].get<long long>();
        return frame;
    };
    auto answers_in = [](const std::vector<nlohmann::json>& lines) {
        int n = 0;
        for (const auto& j : lines) n += j.value("kind", "") == "answer";
        return n;
    };
    long long frame_at_lock = -1, frame_at_release = -1;
    int answers_at_release = -1;
    std::string lock_problem;
    std::thread console([&] {
        try {
            const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
            auto started = [&] {
                for (const auto& j : read_log())
                    if (j.value("kind", "") == "session") return true;
                return false;
            };
            while (!started() && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(2));
            StudyWriteLock lock(f.study);
            frame_at_lock = last_frame(read_log());
            // Held until the frame loop is well past the click (a loop stuck in the save never gets
            // there; the save then fails at the busy timeout, and the loop goes on).
            while (last_frame(read_log()) < click_frame + 60 && std::chrono::steady_clock::now() < give_up)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            const auto lines = read_log();
            frame_at_release = last_frame(lines);
            answers_at_release = answers_in(lines);
            lock.release();
        } catch (const std::exception& e) {
            lock_problem = e.what();
        }
    });
    xr::HeadsetOptions options;
    options.study = std::make_shared<xr::StudySession>(f.study, "P01", "lab");
    options.content = options.study->loadContent();
    options.log = log;
    const auto result = xr::runHeadsetSession(std::move(options));
    console.join();
    ASSERT_TRUE(result.ok) << result.ended;
    ASSERT_EQ(lock_problem, "");
    ASSERT_LT(frame_at_lock, click_frame) << "the lock came after the click: nothing was tested";
    EXPECT_GE(frame_at_release, click_frame + 60);
    EXPECT_EQ(answers_at_release, 0) << "an answer was reported saved while the study was locked";
    const auto lines = read_log();
    for (const auto& j : lines) EXPECT_NE(j.value("kind", ""), "problem") << j.dump();
    EXPECT_EQ(answers_in(lines), 2);
    study::StudyDatabase db(f.study);
    std::map<std::string, double> stored;
    for (const study::Answer& a : db.currentAnswers("P01", "lab")) stored[a.key.condition] = a.value;
    const auto& order = f.plan.participant("P01")->visit("lab")->conditions;
    EXPECT_EQ(stored.size(), 2u);
    EXPECT_EQ(stored[order[0]], 3) << "A's answer, given while the study was locked";
    EXPECT_EQ(stored[order[1]], 6) << "B's, clicked while A's was being stored";
    // The held click on B's letter showed B in the headset too (a later click that picked nothing
    // must not undo that).
    int switches_to_b = 0;
    for (const auto& j : lines) switches_to_b += j.value("kind", "") == "switch" && j.value("by", "") == "panel" && j.value("index", -1) == 1;
    EXPECT_EQ(switches_to_b, 1);
}

struct Entered {
    std::string participant, room, condition, questionnaire, item, device;
    double value;
    bool operator<(const Entered& o) const {
        return std::tie(participant, room, condition, questionnaire, item) < std::tie(o.participant, o.room, o.condition, o.questionnaire, o.item);
    }
};

TEST(StudyHeadset, AWholeScriptedStudyIsExportedAsEntered) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const StudyFixture f = makeFixture("whole-study");
    std::map<std::tuple<std::string, std::string, std::string, std::string, std::string>, std::pair<double, std::string>> expected;
    auto expect = [&](const std::string& p, const std::string& r, const std::string& c, const std::string& q, const std::string& i, double v,
                      const std::string& device) { expected[{p, r, c, q, i}] = {v, device}; };
    int sessions = 0;
    for (const study::Participant& participant : f.plan.participants)
        for (const study::RoomVisit& visit : participant.visits) {
            const auto& order = visit.conditions;  // A, B, C in the headset
            // The participant, on the panel: visual clarity of A (5), then B after the A button (3),
            // then C picked on the panel (7), on to depth (C: 2), back to visual clarity and C
            // changed to 6; the panel closed with the menu button.
            PanelScript script;
            script.button("left", "menu");
            script.click(xr::QuestionnairePanel::valueButton(4, 7));
            script.button("right", "a");
            script.click(xr::QuestionnairePanel::valueButton(2, 7));
            script.click(xr::QuestionnairePanel::letterButton(2, 3));
            script.click(xr::QuestionnairePanel::valueButton(6, 7));
            script.click(xr::QuestionnairePanel::nextButton());
            script.click(xr::QuestionnairePanel::valueButton(1, 7));
            script.click(xr::QuestionnairePanel::backButton());
            const int capture = script.frame() + 1;
            script.click(xr::QuestionnairePanel::valueButton(5, 7));
            script.button("left", "menu");
            xrtest::SimulatorEnvironment env;
            env.eye_size = sessions == 0 ? "320x352" : "64x64";
            env.world = f.scan;
            env.dir = kTmp / ("session-" + participant.id + "-" + visit.room);
            env.script_json = script.json(sessions == 0 ? capture : -1);
            env.apply();
            xr::HeadsetOptions options;
            options.study = std::make_shared<xr::StudySession>(f.study, participant.id, visit.room);
            options.content = options.study->loadContent();
            options.log = env.dir / "session.jsonl";
            options.hud = sessions == 0;
            const auto result = xr::runHeadsetSession(std::move(options));
            ASSERT_TRUE(result.ok) << result.ended;
            expect(participant.id, visit.room, order[0], "visual_consistency", "visual_clarity", 5, "headset");
            expect(participant.id, visit.room, order[1], "visual_consistency", "visual_clarity", 3, "headset");
            expect(participant.id, visit.room, order[2], "visual_consistency", "visual_clarity", 6, "headset");
            expect(participant.id, visit.room, order[2], "visual_consistency", "depth", 2, "headset");
            if (sessions == 0) std::cout << "panel screenshot: " << env.capture(capture, 0) << "\n";
            ++sessions;

            // The experimenter, at the console: depth of A and B as said aloud, alignment of each,
            // the TLX; and a correction of the participant's B clarity.
            study::StudyDatabase console(f.study);
            auto enter = [&](const std::string& c, const std::string& q, const std::string& i, double v) {
                console.record({participant.id, visit.room, c, q, i}, v, "console");
                expect(participant.id, visit.room, c, q, i, v, "console");
            };
            enter(order[0], "visual_consistency", "depth", 4);
            enter(order[1], "visual_consistency", "depth", 6);
            for (const auto& c : order) enter(c, "alignment", "registration_satisfaction", 1 + static_cast<int>(c.size()) % 5);
            for (const auto& item : console.questionnaire("nasa_tlx")->items) enter("", "nasa_tlx", item.id, 3);
            enter(order[1], "visual_consistency", "visual_clarity", 4);
        }

    study::StudyDatabase db(f.study);
    ASSERT_EQ(db.integrityCheck(), "ok");
    const auto files = study::exportCsv(db, (kTmp / "export").string());
    std::ifstream answers(kTmp / "export" / "answers.csv");
    std::string line;
    std::getline(answers, line);
    std::size_t rows = 0;
    for (; std::getline(answers, line); ++rows) {
        std::vector<std::string> v;
        std::stringstream s(line);
        for (std::string field; std::getline(s, field, ',');) v.push_back(field);
        ASSERT_GE(v.size(), 12u) << line;
        const auto it = expected.find({v[0], v[1], v[3], v[5], v[7]});
        ASSERT_NE(it, expected.end()) << "exported but never entered: " << line;
        EXPECT_EQ(std::stod(v[8]), it->second.first) << line;
        EXPECT_EQ(v[11], it->second.second) << line;
    }
    EXPECT_EQ(rows, expected.size()) << "every entered answer is exported once";
    // The history keeps the participant's changed answer and the experimenter's correction.
    int replaced = 0;
    for (const study::Answer& a : db.allAnswers()) replaced += a.replaces ? 1 : 0;
    EXPECT_EQ(replaced, 2 * sessions);
    // The sessions' logs are joined: switches by the controller and by the panel, viewing times.
    const auto sessions_recorded = db.sessions();
    ASSERT_EQ(sessions_recorded.size(), static_cast<std::size_t>(sessions));
    for (const auto& s : sessions_recorded) EXPECT_EQ(s.ended_reason, "the user left");
    std::ifstream events(kTmp / "export" / "session_events.csv");
    const std::string text((std::istreambuf_iterator<char>(events)), std::istreambuf_iterator<char>());
    std::size_t panel_switches = 0, answer_events = 0;
    for (std::size_t at = text.find("by\"\":\"\"panel"); at != std::string::npos; at = text.find("by\"\":\"\"panel", at + 1)) ++panel_switches;
    for (std::size_t at = text.find(",answer,"); at != std::string::npos; at = text.find(",answer,", at + 1)) ++answer_events;
    EXPECT_EQ(panel_switches, static_cast<std::size_t>(sessions)) << text.substr(0, 3000);
    EXPECT_EQ(answer_events, static_cast<std::size_t>(5 * sessions));
    std::ifstream viewing(kTmp / "export" / "viewing_time.csv");
    std::size_t viewing_rows = 0;
    for (std::getline(viewing, line); std::getline(viewing, line);) ++viewing_rows;
    EXPECT_EQ(viewing_rows, static_cast<std::size_t>(3 * sessions)) << "each session showed all three reconstructions";
}

// The headset process killed (SIGKILL) at random moments while the participant answers on the
// panel: every answer its log reports as saved (the panel shows it chosen only then) is in the study.
TEST(StudyHeadset, KillingTheHeadsetProcessLosesNoSavedAnswer) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const StudyFixture f = makeFixture("kill-headset", /*tiny=*/true);
    // Page after page of per-reconstruction and per-room answers, as fast as the script goes.
    PanelScript script;
    script.button("left", "menu");
    for (int k = 0; k < 60; ++k) {
        script.click(xr::QuestionnairePanel::valueButton(k % 5, 7));
        if (k % 3 == 2) script.click(xr::QuestionnairePanel::nextButton());
        if (k % 7 == 6) script.click(xr::QuestionnairePanel::letterButton(k % 3, 3));
    }
    xrtest::SimulatorEnvironment env;
    env.dir = kTmp / "kill-headset-sim";
    env.script_json = script.json();
    env.apply();  // the simulator's built-in room: cheap to draw
    std::mt19937 random(1812);
    std::size_t logged_answers = 0;
    int killed = 0;
    for (int round = 0; round < 6; ++round) {
        const fs::path log = env.dir / ("session-" + std::to_string(round) + ".jsonl");
        const pid_t pid = fork();
        if (pid == 0) {
            execl(MRC_XR_PROGRAM, MRC_XR_PROGRAM, "--study", f.study.c_str(), "--participant", "P01", "--room", "lab", "--log", log.c_str(),
                  static_cast<char*>(nullptr));
            _exit(127);
        }
        ASSERT_GT(pid, 0);
        // The countdown starts once the participant's first answer of the round is logged (a loaded
        // machine takes a while to start the session; a kill before any answer tests nothing).
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        for (;;) {
            std::ifstream partial(log);
            const std::string text((std::istreambuf_iterator<char>(partial)), std::istreambuf_iterator<char>());
            if (text.find("\"kind\":\"answer\"") != std::string::npos || std::chrono::steady_clock::now() > give_up) break;
            if (waitpid(pid, nullptr, WNOHANG) == pid) break;  // ended by itself: said below
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 2500)(random)));
        if (kill(pid, SIGKILL) == 0) ++killed;
        int status = 0;
        waitpid(pid, &status, 0);
        study::StudyDatabase db(f.study);
        ASSERT_EQ(db.integrityCheck(), "ok") << "round " << round;
        std::map<std::int64_t, study::Answer> stored;
        for (const study::Answer& a : db.allAnswers()) stored[a.id] = a;
        std::ifstream in(log);
        for (std::string line; std::getline(in, line);) {
            const auto j = nlohmann::json::parse(line, nullptr, false);
            if (j.is_discarded() || j.value("kind", "") != "answer") continue;  // the line being written at the kill
            const auto id = j["answer_id"].get<std::int64_t>();
            ASSERT_TRUE(stored.count(id)) << "round " << round << ": answer " << id << " was shown as saved and is lost";
            EXPECT_EQ(stored[id].value, j["value"].get<double>());
            EXPECT_EQ(stored[id].key.item, j["item"].get<std::string>());
            ++logged_answers;
        }
    }
    EXPECT_GE(killed, 4) << "the sessions were meant to be killed, not to end";
    // Each round was killed after its first saved answer at the earliest; a loaded machine gives fewer.
    EXPECT_GE(logged_answers, 6u) << "the kills were meant to fall among the answers";
    std::cout << "killed the headset " << killed << " times; " << logged_answers << " saved answers all kept\n";
}

// The study session's own layers (the questionnaire panel's world-fixed sRGB quad, its swapchain
// uploads) and actions (the pointer pose, the menu button) under the Khronos core validation layer.
TEST(StudyHeadset, AStudySessionRaisesNoErrorInTheKhronosValidationLayer) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    if (!fs::exists("/usr/share/openxr/1/api_layers/explicit.d/XrApiLayer_core_validation.x86_64-linux-gnu.json"))
        GTEST_SKIP() << "the Khronos core validation layer is not installed (Debian package openxr-layer-corevalidation)";
    const StudyFixture f = makeFixture("validation", /*tiny=*/true);
    PanelScript script;
    script.button("left", "menu");
    script.click(xr::QuestionnairePanel::valueButton(3, 7));
    script.button("right", "a");
    script.click(xr::QuestionnairePanel::valueButton(5, 7));
    script.click(xr::QuestionnairePanel::nextButton());
    script.button("left", "menu");
    // wivrn: Debian's 1.0.20 layer refuses XrCompositionLayerPassthroughFB (test_headset.cpp says why).
    xrtest::SimulatorEnvironment env;
    env.profile = "wivrn";
    env.dir = kTmp / "validation-sim";
    env.script_json = script.json();
    env.validation_layer = true;
    env.apply();
    xr::HeadsetOptions options;
    options.study = std::make_shared<xr::StudySession>(f.study, "P01", "lab");
    options.content = options.study->loadContent();
    options.log = env.dir / "session.jsonl";
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    const auto result = xr::runHeadsetSession(std::move(options));
    const std::string out = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
    EXPECT_TRUE(result.ok) << result.ended;
    EXPECT_NE(out.find("Core Validation output type: text"), std::string::npos) << "the layer watched: " << out;
    if (fs::exists(env.validationLog())) {  // written only when the layer has something to say
        std::ifstream in(env.validationLog());
        const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_EQ(log.find("VALID_ERROR"), std::string::npos) << log.substr(0, 4000);
    }
    EXPECT_EQ(study::StudyDatabase(f.study).answerCount(), 2) << "the panel was used, not only shown";
}

TEST(StudyHeadset, AWrongParticipantOrRoomIsNamedAndNothingRuns) {
    const StudyFixture f = makeFixture("wrong-participant");
    EXPECT_THROW(xr::StudySession(f.study, "P99", "lab"), mrc::Error);
    EXPECT_THROW(xr::StudySession(f.study, "P01", "kitchen"), mrc::Error);
    try {
        xr::StudySession(f.study, "P99", "lab");
    } catch (const mrc::Error& e) {
        EXPECT_NE(std::string(e.what()).find("P99"), std::string::npos) << e.what();
    }
}

}  // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);  // QPainter's fonts
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
