// A Message (mrc/util/message.h) in a JSON document, so that a result read back later (a project
// reopened, a report written from a document) can still be shown in the reader's language:
// {"context": "Verdict", "template": "max clique of %1 ...", "args": [{"count": 12}, ...]},
// each argument one of {"text": ...}, {"count": ...}, {"number": ..., "decimals": ...} or
// {"message": {...}}. docs/registration-result.md lists where documents carry them.
#pragma once

#include "mrc/util/message.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace mrc {

nlohmann::json toJson(const Message& message);
nlohmann::json toJson(const std::vector<Message>& messages);
// Throws ParameterError naming `where` when the JSON is no message.
Message messageFromJson(const nlohmann::json& json, const std::string& where);
// Messages as a document stores them: the structured `messages` when they are there and as many
// as the English `texts`, else the English texts as plain messages (an older document's).
std::vector<Message> messagesFromJson(const nlohmann::json* messages, const std::vector<std::string>& texts,
                                      const std::string& where);

}  // namespace mrc
