#include "mrc/study/questionnaire.h"

#include "mrc/study/questionnaire_resources.h"  // generated: kQuestionnaireResources
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace mrc::study {

std::string Text::in(const std::string& language) const {
    if (auto it = by_language.find(language); it != by_language.end() && !it->second.empty()) return it->second;
    // "de_DE" -> "de"
    if (auto it = by_language.find(language.substr(0, 2)); it != by_language.end() && !it->second.empty()) return it->second;
    if (auto it = by_language.find("en"); it != by_language.end()) return it->second;
    return by_language.empty() ? std::string() : by_language.begin()->second;
}

bool Scale::contains(double value) const {
    if (!std::isfinite(value) || value < min - 1e-9 || value > max + 1e-9) return false;
    const double steps = (value - min) / step;
    return std::abs(steps - std::round(steps)) < 1e-6;
}

int Scale::points() const { return static_cast<int>(std::lround((max - min) / step)) + 1; }
double Scale::value(int index) const { return min + index * step; }

const Item* Questionnaire::item(const std::string& wanted) const {
    for (const Item& i : items)
        if (i.id == wanted) return &i;
    return nullptr;
}

const std::map<double, Text>& Questionnaire::anchorsFor(const Item& i) const { return i.anchors.empty() ? anchors : i.anchors; }

std::string ratedName(Rated rated) { return rated == Rated::PerRoom ? "per_room" : "per_reconstruction"; }

namespace {

using nlohmann::json;

Text readText(const json& j, const std::string& source, const std::string& where) {
    if (!j.is_object()) throw FileError(source, where + ": expected an object of texts by language (en, de, zh_CN)");
    Text text;
    for (const auto& [language, value] : j.items()) {
        if (!value.is_string()) throw FileError(source, where + "." + language + ": expected a string");
        text.by_language[language] = value.get<std::string>();
    }
    if (!text.by_language.count("en")) throw FileError(source, where + ": no English text");
    return text;
}

double number(const json& j, const std::string& source, const std::string& where) {
    if (!j.is_number() || !std::isfinite(j.get<double>())) throw FileError(source, where + ": expected a number");
    return j.get<double>();
}

std::map<double, Text> readAnchors(const json& j, const Scale& scale, const std::string& source, const std::string& where) {
    std::map<double, Text> anchors;
    if (j.is_null()) return anchors;
    if (!j.is_object()) throw FileError(source, where + ": expected an object");
    for (const auto& [key, text] : j.items()) {
        double value = 0;
        if (key == "min") value = scale.min;
        else if (key == "max") value = scale.max;
        else {
            try {
                std::size_t used = 0;
                value = std::stod(key, &used);
                if (used != key.size()) throw std::invalid_argument(key);
            } catch (const std::exception&) {
                throw FileError(source, where + "." + key + ": an anchor's key is a scale value, \"min\" or \"max\"");
            }
        }
        if (!scale.contains(value)) throw FileError(source, where + "." + key + ": not on the scale");
        anchors[value] = readText(text, source, where + "." + key);
    }
    return anchors;
}

}  // namespace

Questionnaire parseQuestionnaire(const std::string& json_text, const std::string& source, const std::string& variant) {
    json doc;
    try {
        doc = json::parse(json_text);
    } catch (const json::parse_error& e) {
        throw FileError(source, std::string("not valid JSON: ") + e.what(), FileLocation::atByte(e.byte));
    }
    if (!doc.is_object() || doc.value("schema", std::string()) != "mrcompare.questionnaire/1")
        throw FileError(source, "not a questionnaire (schema mrcompare.questionnaire/1)");
    Questionnaire q;
    q.source_json = json_text;
    if (!doc.contains("id") || !doc["id"].is_string() || doc["id"].get<std::string>().empty()) throw FileError(source, "id: expected a name");
    q.id = doc["id"].get<std::string>();
    const std::string rated = doc.value("rated", std::string());
    if (rated == "per_room") q.rated = Rated::PerRoom;
    else if (rated == "per_reconstruction") q.rated = Rated::PerReconstruction;
    else throw FileError(source, "rated: expected \"per_reconstruction\" or \"per_room\"");
    q.title = readText(doc.value("title", json()), source, "title");
    q.instructions = doc.contains("instructions") ? readText(doc["instructions"], source, "instructions") : Text{};
    if (!doc.contains("scale") || !doc["scale"].is_object()) throw FileError(source, "scale: expected an object");
    const json& scale = doc["scale"];
    q.scale.min = number(scale.value("min", json()), source, "scale.min");
    q.scale.max = number(scale.value("max", json()), source, "scale.max");
    q.scale.step = number(scale.value("step", json(1)), source, "scale.step");
    q.scale.display_offset = scale.value("display_offset", 0);
    if (doc.contains("variants")) {
        if (!doc["variants"].is_object()) throw FileError(source, "variants: expected an object");
        for (const auto& [name, v] : doc["variants"].items()) q.variants.push_back(name);
        q.variant = variant.empty() ? doc.value("default_variant", q.variants.front()) : variant;
        if (!doc["variants"].contains(q.variant)) {
            std::string known;
            for (const auto& v : q.variants) known += (known.empty() ? "" : ", ") + v;
            throw ParameterError("questionnaire " + q.id + " has no variant '" + q.variant + "' (" + known + ")");
        }
        const json& v = doc["variants"][q.variant];
        q.scale.min = number(v.value("min", json()), source, "variants." + q.variant + ".min");
        q.scale.max = number(v.value("max", json()), source, "variants." + q.variant + ".max");
        q.scale.step = number(v.value("step", json(1)), source, "variants." + q.variant + ".step");
    } else if (!variant.empty()) {
        throw ParameterError("questionnaire " + q.id + " has no variants (asked for '" + variant + "')");
    }
    if (!(q.scale.max > q.scale.min) || !(q.scale.step > 0) || q.scale.points() > 101)
        throw FileError(source, "scale: needs min < max, a positive step and at most 101 points");
    q.anchors = readAnchors(scale.value("anchors", json()), q.scale, source, "scale.anchors");
    if (!doc.contains("items") || !doc["items"].is_array() || doc["items"].empty()) throw FileError(source, "items: expected a list of items");
    for (std::size_t k = 0; k < doc["items"].size(); ++k) {
        const json& j = doc["items"][k];
        const std::string where = "items[" + std::to_string(k) + "]";
        if (!j.is_object() || !j.contains("id") || !j["id"].is_string() || j["id"].get<std::string>().empty())
            throw FileError(source, where + ".id: expected a name");
        Item item;
        item.id = j["id"].get<std::string>();
        if (q.item(item.id)) throw FileError(source, where + ".id: '" + item.id + "' comes twice");
        item.text = readText(j.value("text", json()), source, where + ".text");
        item.anchors = readAnchors(j.value("anchors", json()), q.scale, source, where + ".anchors");
        for (const auto& s : j.value("subscales", json::array())) item.subscales.push_back(s.get<std::string>());
        for (const auto& s : j.value("pair", json::array())) item.pair.push_back(s.get<std::string>());
        if (j.contains("higher_is_better")) {
            if (!j["higher_is_better"].is_boolean()) throw FileError(source, where + ".higher_is_better: expected true or false");
            item.higher_is_better = j["higher_is_better"].get<bool>();
        }
        q.items.push_back(std::move(item));
    }
    return q;
}

const std::vector<std::string>& builtinQuestionnaireIds() {
    static const std::vector<std::string> ids = {"visual_consistency", "alignment", "nasa_tlx", "nasa_tlx_weights", "ssq", "umux_lite"};
    return ids;
}

Questionnaire builtinQuestionnaire(const std::string& id, const std::string& variant) {
    for (const auto& resource : kQuestionnaireResources)
        if (resource.id == id) return parseQuestionnaire(resource.json, "resources/questionnaires/" + id + ".json", variant);
    std::string known;
    for (const auto& k : builtinQuestionnaireIds()) known += (known.empty() ? "" : ", ") + k;
    throw ParameterError("unknown questionnaire '" + id + "' (" + known + ")");
}

}  // namespace mrc::study
