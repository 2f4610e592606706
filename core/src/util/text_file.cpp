#include "mrc/util/text_file.h"

#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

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

nlohmann::json readJsonFile(const std::string& path) {
    const std::string text = readTextFile(path);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw FileError(path, std::string("not valid JSON: ") + e.what(), FileLocation::atByte(e.byte));
    }
}

}  // namespace mrc
