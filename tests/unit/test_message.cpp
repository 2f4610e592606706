// The engine's sentences: English for the CLI and documents, any language through a Language,
// and back from a document's JSON.
#include "mrc/util/error.h"
#include "mrc/util/message.h"
#include "mrc/util/message_json.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

namespace mrc {
namespace {

// A stand-in for the studio's translations: German templates for two sentences.
Language german() {
    const auto translate = [](const char* context, const char* text) -> std::string {
        const std::string c(context), t(text);
        if (c == "Verdict" && t == "only %1% of the source lies within %2 mm of the target (%3% required)")
            return "nur %1 % der Quelle liegen innerhalb von %2 mm des Ziels (%3 % verlangt)";
        if (c == "Verdict" && t == "fine: %1") return "fein: %1";
        if (c == "ReadWarning" && t == "%1: dropped %2 points with NaN or infinite coordinates")
            return "%1: %2 Punkte mit NaN- oder unendlichen Koordinaten verworfen";
        return text;
    };
    return Language{translate, std::string(1, ','), std::string(1, '.')};
}

TEST(Message, EnglishHasNoGroupingAndAPointTheLanguageItsOwnForms) {
    const Message m = sentence("ReadWarning", "%1: dropped %2 points with NaN or infinite coordinates").with("/data/room,1.ply", 1234567);
    EXPECT_EQ(m.text(), "/data/room,1.ply: dropped 1234567 points with NaN or infinite coordinates");
    EXPECT_EQ(m.text(german()), "/data/room,1.ply: 1.234.567 Punkte mit NaN- oder unendlichen Koordinaten verworfen")
        << "the path stays as it is; only the count takes the language's form";
    const Message share = sentence("Verdict", "only %1% of the source lies within %2 mm of the target (%3% required)")
                              .with(percent(0.4567), number(50.0, 0), percent(0.3));
    EXPECT_EQ(share.text(), "only 46% of the source lies within 50 mm of the target (30% required)");
    EXPECT_EQ(share.text(german()), "nur 46 % der Quelle liegen innerhalb von 50 mm des Ziels (30 % verlangt)");
    std::ostringstream out;
    out << share;
    EXPECT_EQ(out.str(), share.text()) << "the CLI prints the English";
}

TEST(Message, NestedSentencesAndNumbersAreEachInTheLanguage) {
    const Message inner = sentence("Verdict", "moved %1 m").with(number(-0.126, 2));
    const Message outer = sentence("Verdict", "fine: %1").with(inner);
    EXPECT_EQ(outer.text(), "fine: moved -0.13 m");
    EXPECT_EQ(outer.text(german()), "fein: moved -0,13 m") << "an untranslated inner template keeps its English words";
    EXPECT_EQ(Language{}.count(-1234), "-1234");
    EXPECT_EQ(german().count(-1234), "-1.234");
    EXPECT_EQ(german().count(999), "999");
}

TEST(Message, SignificantWritesAsManyDecimalsAsTheValueNeeds) {
    EXPECT_EQ(Message("", "%1", {significant(0.05)}).text(), "0.05");
    EXPECT_EQ(Message("", "%1", {significant(0.2)}).text(), "0.2");
    EXPECT_EQ(Message("", "%1", {significant(0.0333333)}).text(), "0.03333");
    EXPECT_EQ(Message("", "%1", {significant(12.0)}).text(), "12");
    EXPECT_EQ(Message("", "%1", {significant(0.05)}).text(german()), "0,05");
}

TEST(Message, PlainWordsAreShownAsTheyAreInEveryLanguage) {
    const Message plain("a plugin's own words with %1 in them");
    EXPECT_EQ(plain.text(), "a plugin's own words with %1 in them");
    EXPECT_EQ(plain.text(german()), "a plugin's own words with %1 in them");
    EXPECT_TRUE(Message().empty());
    EXPECT_EQ(Message().text(german()), "");
}

TEST(Message, JsonRoundTripKeepsEveryKindOfArgument) {
    const Message m = sentence("Verdict", "%1 %2 %3 %4")
                          .with("+z", std::size_t(42), number(3.14159, 3), sentence("Setting", "--voxel %1").with(significant(0.1)));
    const nlohmann::json j = toJson(m);
    EXPECT_EQ(j["template"], "%1 %2 %3 %4");
    EXPECT_EQ(j["args"][1]["count"], 42);
    const Message back = messageFromJson(nlohmann::json::parse(j.dump()), "here");
    EXPECT_EQ(back, m);
    EXPECT_EQ(back.text(), "+z 42 3.142 --voxel 0.1");
}

TEST(Message, HostileJsonIsRefusedNamingThePlace) {
    const auto refused = [](const char* text) {
        try {
            messageFromJson(nlohmann::json::parse(text), "verdict.reason_messages[3]");
        } catch (const ParameterError& e) {
            EXPECT_NE(std::string(e.what()).find("verdict.reason_messages[3]"), std::string::npos) << e.what();
            return true;
        }
        return false;
    };
    EXPECT_TRUE(refused("42"));
    EXPECT_TRUE(refused(R"({"context": "Verdict"})"));
    EXPECT_TRUE(refused(R"({"template": "%1", "args": [{"colour": 1}]})"));
    EXPECT_TRUE(refused(R"({"template": "%1", "args": [{"number": 1, "decimals": 400}]})"));
    EXPECT_TRUE(refused(R"({"template": "%1", "args": [1,2,3,4,5,6,7,8,9,10]})"));
    // Nesting without end is refused, not followed until the stack runs out.
    std::string deep = R"({"template": "x"})";
    for (int i = 0; i < 50; ++i) deep = R"({"template": "%1", "args": [{"message": )" + deep + "}]}";
    EXPECT_TRUE(refused(deep.c_str()));
    // Messages whose count differs from the English texts' are not trusted: the texts are used.
    const nlohmann::json verdict = {{"reasons", {"only one"}},
                                    {"reason_messages", nlohmann::json::array({toJson(Message("a")), toJson(Message("b"))})}};
    const auto texts = messagesOrTexts(verdict, "reasons", "reason_messages", "verdict");
    ASSERT_EQ(texts.size(), 1u);
    EXPECT_EQ(texts[0].text(), "only one");
}

}  // namespace
}  // namespace mrc
