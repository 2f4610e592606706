// What a reader tells besides the data: recoverable problems (dropped NaN points, repaired
// quaternions, ignored properties), each naming the file and place.
#pragma once

#include "mrc/util/message.h"

#include <string>
#include <vector>

namespace mrc::io {

struct ReadReport {
    std::vector<Message> warnings;  // sentences in context "ReadWarning" (mrc/util/message.h)
    void warn(Message message) { warnings.push_back(std::move(message)); }
    // Words with no translation: a plugin's own.
    void warn(std::string plain) { warnings.emplace_back(std::move(plain)); }
};

}  // namespace mrc::io
