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
// A sentence a document holds twice, as English text under `text_key` and as a message under
// `message_key`: the message when it is there, else the text as plain words (an older
// document's); empty when neither is. `where` names the object in errors ("attempts").
Message messageOrText(const nlohmann::json& object, const std::string& text_key, const std::string& message_key,
                      const std::string& where);
// The same for a list: the messages when they are there and as many as the English texts, else
// the texts. The texts must be there (json's out_of_range otherwise, as for any required key).
std::vector<Message> messagesOrTexts(const nlohmann::json& object, const std::string& texts_key, const std::string& messages_key,
                                     const std::string& where);

}  // namespace mrc
