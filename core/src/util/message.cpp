#include "mrc/util/message.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>

namespace mrc {

std::string Language::number(double value, int decimals) const {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string out(buffer);
    if (decimal_point != ".")
        if (const auto dot = out.find('.'); dot != std::string::npos) out.replace(dot, 1, decimal_point);
    return out;
}

std::string Language::count(long long value) const {
    std::string digits = std::to_string(value < 0 ? -static_cast<unsigned long long>(value) : static_cast<unsigned long long>(value));
    if (!group_separator.empty())
        for (std::ptrdiff_t at = static_cast<std::ptrdiff_t>(digits.size()) - 3; at > 0; at -= 3)
            digits.insert(static_cast<std::size_t>(at), group_separator);
    return value < 0 ? "-" + digits : digits;
}

std::string fill(const std::string& text, const std::vector<std::string>& values) {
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

MessageArg significant(double value, int digits) {
    if (!std::isfinite(value) || value == 0.0) return number(value, 0);
    const int most = std::clamp(digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(value)))), 0, 12);
    int decimals = 0;
    for (; decimals < most; ++decimals) {
        const double scale = std::pow(10.0, decimals);
        if (std::abs(std::round(value * scale) / scale - value) <= 1e-9 * std::abs(value)) break;
    }
    return number(value, decimals);
}

MessageArg::MessageArg(const Message& message) : kind(Kind::Nested), nested{message} {}

bool MessageArg::operator==(const MessageArg& other) const {
    return kind == other.kind && text == other.text && count == other.count && number == other.number &&
           decimals == other.decimals && nested == other.nested;
}

bool Message::operator==(const Message& other) const {
    return context_ == other.context_ && english_ == other.english_ && args_ == other.args_;
}

std::string Message::text() const { return text(Language{}); }

std::string Message::text(const Language& language) const {
    if (args_.empty() && context_.empty()) return english_;
    std::vector<std::string> values;
    values.reserve(args_.size());
    for (const MessageArg& arg : args_) {
        switch (arg.kind) {
            case MessageArg::Kind::Verbatim: values.push_back(arg.text); break;
            case MessageArg::Kind::Count: values.push_back(language.count(arg.count)); break;
            case MessageArg::Kind::Number: values.push_back(language.number(arg.number, arg.decimals)); break;
            case MessageArg::Kind::Nested: values.push_back(arg.nested.empty() ? std::string() : arg.nested.front().text(language)); break;
        }
    }
    const std::string form = context_.empty() ? english_ : language.phrase(context_.c_str(), english_.c_str());
    return fill(form, values);
}

std::ostream& operator<<(std::ostream& out, const Message& message) { return out << message.text(); }

std::vector<std::string> englishTexts(const std::vector<Message>& messages) {
    std::vector<std::string> out;
    out.reserve(messages.size());
    for (const Message& m : messages) out.push_back(m.text());
    return out;
}

}  // namespace mrc
