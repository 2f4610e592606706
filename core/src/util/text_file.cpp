#include "mrc/util/text_file.h"

#include "mrc/util/error.h"

#include <fstream>
#include <sstream>

namespace mrc {

std::string readTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileError(path, "cannot open");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace mrc
