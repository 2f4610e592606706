// What a reader tells besides the data: recoverable problems (dropped NaN points, repaired
// quaternions, ignored properties), each naming the file and place.
#pragma once

#include <string>
#include <vector>

namespace mrc::io {

struct ReadReport {
    std::vector<std::string> warnings;
    void warn(std::string message) { warnings.push_back(std::move(message)); }
};

}  // namespace mrc::io
