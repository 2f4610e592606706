// A study loses no answer that was reported as saved: `mrcompare study record` (the same storage
// code as the studio's console and the headset panel) is killed with SIGKILL at random moments
// while it stores a stream of answers, many times; after each kill the database is reopened and
// every acknowledged answer must be there, with its value, and nothing half-written.
#include "test_helpers.h"

#include "mrc/study/database.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <map>
#include <poll.h>
#include <random>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace mrc::study {
namespace {

using nlohmann::json;

struct Child {
    pid_t pid = -1;
    int in = -1, out = -1;
};

Child startRecorder(const std::string& file) {
    int to_child[2], from_child[2];
    EXPECT_EQ(pipe(to_child), 0);
    EXPECT_EQ(pipe(from_child), 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, to_child[0], 0);
    posix_spawn_file_actions_adddup2(&actions, from_child[1], 1);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    for (int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) posix_spawn_file_actions_addclose(&actions, fd);
    std::string program = MRC_MRCOMPARE, command = "study", sub = "record", path = file, device = "--device", which = "headset";
    char* argv[] = {program.data(), command.data(), sub.data(), path.data(), device.data(), which.data(), nullptr};
    Child child;
    EXPECT_EQ(posix_spawn(&child.pid, program.c_str(), &actions, nullptr, argv, environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    close(to_child[0]);
    close(from_child[1]);
    child.in = to_child[1];
    child.out = from_child[0];
    fcntl(child.out, F_SETFL, O_NONBLOCK);
    return child;
}

TEST(StudyCrash, KillNineAtRandomMomentsLosesNoAcknowledgedAnswer) {
    const std::string dir = test::tempDir("study_crash");
    const std::string file = dir + "/crash.mrcstudy";
    StudyPlan plan;
    plan.name = "crash";
    plan.conditions = {"a", "b"};
    plan.rooms = {{"r1", "", {}}, {"r2", "", {}}};
    plan.questionnaires = {{"ssq", ""}, {"alignment", ""}};
    for (const char* id : {"P01", "P02", "P03"}) plan.participants.push_back({id, {{"r1", {"a", "b"}}, {"r2", {"b", "a"}}}});
    StudyDatabase::create(file, plan);
    const auto ssq = builtinQuestionnaire("ssq");

    std::mt19937 random(20261218);
    std::map<std::int64_t, json> acknowledged;  // id -> what the recorder said it saved
    int kills = 0;
    const int rounds = 30;
    for (int round = 0; round < rounds; ++round) {
        Child child = startRecorder(file);
        signal(SIGPIPE, SIG_IGN);
        // Write a stream of answers (some replacing earlier ones) and read the acknowledgements,
        // until a random moment; then SIGKILL, mid-transaction or between answers.
        // The countdown starts at the round's first acknowledgement: a loaded machine takes a while
        // to start the recorder, and a kill before it stores anything would test nothing.
        const auto delay = std::chrono::milliseconds(std::uniform_int_distribution<int>(5, 250)(random));
        const auto started = std::chrono::steady_clock::now();
        auto deadline = started + std::chrono::seconds(20);
        const std::size_t before_round = acknowledged.size();
        std::string pending;
        bool writing = true;
        while (std::chrono::steady_clock::now() < deadline) {
            if (acknowledged.size() > before_round && deadline - std::chrono::steady_clock::now() > delay)
                deadline = std::chrono::steady_clock::now() + delay;
            if (writing) {
                json answer = {{"participant", "P0" + std::to_string(1 + random() % 3)}, {"room", random() % 2 ? "r1" : "r2"}};
                if (random() % 2) {
                    answer["questionnaire"] = "ssq";
                    answer["item"] = ssq.items[random() % ssq.items.size()].id;
                    answer["value"] = static_cast<int>(random() % 4);
                } else {
                    answer["questionnaire"] = "alignment";
                    answer["condition"] = random() % 2 ? "a" : "b";
                    answer["item"] = "rotation_misalignment";
                    answer["value"] = 1 + static_cast<int>(random() % 5);
                }
                const std::string line = answer.dump() + "\n";
                if (write(child.in, line.data(), line.size()) < 0) writing = false;
            }
            pollfd p{child.out, POLLIN, 0};
            if (poll(&p, 1, 1) > 0) {
                char buffer[4096];
                const ssize_t n = read(child.out, buffer, sizeof buffer);
                if (n > 0) pending.append(buffer, static_cast<std::size_t>(n));
            }
            for (auto newline = pending.find('\n'); newline != std::string::npos; newline = pending.find('\n')) {
                const json ack = json::parse(pending.substr(0, newline));
                pending.erase(0, newline + 1);
                ASSERT_TRUE(ack.contains("saved")) << ack.dump();
                acknowledged[ack["saved"].get<std::int64_t>()] = ack;
            }
        }
        kill(child.pid, SIGKILL);
        int status = 0;
        waitpid(child.pid, &status, 0);
        if (WIFSIGNALED(status)) ++kills;
        close(child.in);
        close(child.out);

        StudyDatabase reopened(file);
        ASSERT_EQ(reopened.integrityCheck(), "ok") << "round " << round;
        std::map<std::int64_t, Answer> stored;
        for (const Answer& a : reopened.allAnswers()) stored[a.id] = a;
        for (const auto& [id, ack] : acknowledged) {
            ASSERT_TRUE(stored.count(id)) << "round " << round << ": acknowledged answer " << id << " is lost";
            const Answer& a = stored[id];
            EXPECT_EQ(a.value, ack["value"].get<double>());
            EXPECT_EQ(a.key.participant, ack["participant"]);
            EXPECT_EQ(a.key.item, ack["item"]);
            EXPECT_EQ(a.replaces, ack["replaces"].is_null() ? 0 : ack["replaces"].get<std::int64_t>());
        }
    }
    EXPECT_GT(kills, rounds / 2) << "the recorder was meant to be killed, not to finish";
    EXPECT_GT(acknowledged.size(), 100u) << "too few answers were stored for the test to mean much";
    std::cout << "killed " << kills << " times; " << acknowledged.size() << " acknowledged answers all kept\n";
}

}  // namespace
}  // namespace mrc::study
