#include "mrc/report/report_language.h"

#include <cstdio>
#include <vector>

namespace mrc::report {

std::string ReportLanguage::number(double value, int decimals) const {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string out(buffer);
    if (decimal_point != ".")
        if (const auto dot = out.find('.'); dot != std::string::npos) out.replace(dot, 1, decimal_point);
    return out;
}

std::string fill(const std::string& text, std::initializer_list<std::string> args) {
    const std::vector<std::string> values(args);
    std::string out;
    out.reserve(text.size() + 32);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '%' && i + 1 < text.size() && text[i + 1] >= '1' && text[i + 1] <= '9') {
            const std::size_t k = static_cast<std::size_t>(text[i + 1] - '1');
            if (k < values.size()) {
                out += values[k];
                ++i;
                continue;
            }
        }
        out += text[i];
    }
    return out;
}

}  // namespace mrc::report
