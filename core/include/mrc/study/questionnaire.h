// The study's questionnaires (resources/questionnaires/*.json, schema mrcompare.questionnaire/1,
// built into the program): items with ids and their text in every UI language (en, de, zh_CN),
// one scale (min, max, step; anchors on some of its points; per-item anchors where an item needs
// its own, as TLX Performance does), and whether each item is rated per reconstruction or once
// per room. A questionnaire with "variants" (NASA-TLX 0-10 as in the paper or 0-100 in steps of
// 5; UMUX-LITE 1-5 or 1-7) takes its scale from the variant the plan chose.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace mrc::study {

// One text in the UI languages; in() falls back to English.
struct Text {
    std::map<std::string, std::string> by_language;
    std::string in(const std::string& language) const;
};

enum class Rated { PerReconstruction, PerRoom };

struct Scale {
    double min = 1, max = 7, step = 1;
    int display_offset = 0;  // shown as value + offset (a 7-point bidirectional item: -3..+3)
    bool contains(double value) const;  // on the scale's grid, within [min, max]
    int points() const;                  // how many values it has
    double value(int index) const;       // min + index * step
};

struct Item {
    std::string id;
    Text text;
    std::map<double, Text> anchors;       // replaces the questionnaire's anchors where not empty
    std::vector<std::string> subscales;   // SSQ: nausea, oculomotor, disorientation
    std::vector<std::string> pair;        // TLX weights: the two subscales compared (value 1 or 2)
    // Whether a higher rating means a better reconstruction (false: "how much is it shifted");
    // the report ranks reconstructions by it.
    bool higher_is_better = true;
};

struct Questionnaire {
    std::string id, variant;
    Rated rated = Rated::PerReconstruction;
    Text title, instructions;
    Scale scale;
    std::map<double, Text> anchors;  // value -> label
    std::vector<Item> items;
    std::vector<std::string> variants;  // empty when the scale is fixed
    std::string source_json;            // the definition as read (stored in the study so it stays as run)

    const Item* item(const std::string& id) const;  // nullptr when unknown
    const std::map<double, Text>& anchorsFor(const Item& item) const;
};

// Every built-in questionnaire's id, in the order a study asks them.
const std::vector<std::string>& builtinQuestionnaireIds();
// A built-in questionnaire; variant empty = its default. Throws ParameterError naming what is unknown.
Questionnaire builtinQuestionnaire(const std::string& id, const std::string& variant = "");
// Reads a definition; source names it in errors (FileError for a malformed one).
Questionnaire parseQuestionnaire(const std::string& json_text, const std::string& source, const std::string& variant = "");

std::string ratedName(Rated rated);  // "per_reconstruction" | "per_room"

}  // namespace mrc::study
