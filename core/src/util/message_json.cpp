#include "mrc/util/message_json.h"

#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace mrc {

nlohmann::json toJson(const Message& message) {
    nlohmann::json args = nlohmann::json::array();
    for (const MessageArg& arg : message.args()) {
        switch (arg.kind) {
            case MessageArg::Kind::Verbatim: args.push_back({{"text", arg.text}}); break;
            case MessageArg::Kind::Count: args.push_back({{"count", arg.count}}); break;
            case MessageArg::Kind::Number: args.push_back({{"number", arg.number}, {"decimals", arg.decimals}}); break;
            case MessageArg::Kind::Nested:
                args.push_back({{"message", arg.nested.empty() ? nlohmann::json(nullptr) : toJson(arg.nested.front())}});
                break;
        }
    }
    return {{"context", message.context()}, {"template", message.english()}, {"args", std::move(args)}};
}

nlohmann::json toJson(const std::vector<Message>& messages) {
    nlohmann::json out = nlohmann::json::array();
    for (const Message& m : messages) out.push_back(toJson(m));
    return out;
}

namespace {

Message parse(const nlohmann::json& json, const std::string& where, int depth) {
    const auto bad = [&](const std::string& what) { return ParameterError(where + ": " + what); };
    if (depth > 8) throw bad("messages nested more than 8 deep");
    if (!json.is_object() || !json.contains("template") || !json["template"].is_string())
        throw bad("a message needs a \"template\" string");
    const std::string context = json.contains("context") && json["context"].is_string() ? json["context"].get<std::string>() : "";
    std::vector<MessageArg> args;
    if (json.contains("args")) {
        if (!json["args"].is_array() || json["args"].size() > 9) throw bad("a message's \"args\" is a list of at most 9");
        for (const auto& a : json["args"]) {
            if (!a.is_object()) throw bad("each of a message's args is an object");
            if (a.contains("text") && a["text"].is_string()) {
                args.emplace_back(a["text"].get<std::string>());
            } else if (a.contains("count") && a["count"].is_number_integer()) {
                args.emplace_back(a["count"].get<long long>());
            } else if (a.contains("number") && a["number"].is_number()) {
                const int decimals = a.contains("decimals") && a["decimals"].is_number_integer() ? a["decimals"].get<int>() : 0;
                if (decimals < 0 || decimals > 12) throw bad("a number's \"decimals\" lies in 0..12");
                args.push_back(number(a["number"].get<double>(), decimals));
            } else if (a.contains("message")) {
                args.emplace_back(parse(a["message"], where, depth + 1));
            } else {
                throw bad("an arg is one of \"text\", \"count\", \"number\" or \"message\"");
            }
        }
    }
    if (context.empty() && args.empty()) return Message(json["template"].get<std::string>());
    return Message(context, json["template"].get<std::string>(), std::move(args));
}

}  // namespace

Message messageFromJson(const nlohmann::json& json, const std::string& where) { return parse(json, where, 0); }

Message messageOrText(const nlohmann::json& object, const std::string& text_key, const std::string& message_key,
                      const std::string& where) {
    if (object.contains(message_key)) return messageFromJson(object[message_key], where + "." + message_key);
    return Message(object.value(text_key, std::string()));
}

std::vector<Message> messagesOrTexts(const nlohmann::json& object, const std::string& texts_key, const std::string& messages_key,
                                     const std::string& where) {
    const auto texts = object.at(texts_key).get<std::vector<std::string>>();
    std::vector<Message> out;
    const nlohmann::json* messages = object.contains(messages_key) ? &object[messages_key] : nullptr;
    if (messages && messages->is_array() && messages->size() == texts.size()) {
        for (std::size_t i = 0; i < texts.size(); ++i)
            out.push_back(messageFromJson((*messages)[i], where + "." + messages_key + "[" + std::to_string(i) + "]"));
        return out;
    }
    for (const std::string& t : texts) out.emplace_back(t);
    return out;
}

}  // namespace mrc
