#include "mrc/plugin/parameters.h"

#include "mrc/util/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace mrc::plugin {

const char* toString(ParameterType type) {
    switch (type) {
        case ParameterType::Bool: return "bool";
        case ParameterType::Int: return "int";
        case ParameterType::Double: return "double";
        case ParameterType::String: return "string";
        case ParameterType::Choice: return "choice";
    }
    return "?";
}

namespace {

const ParameterSpec& findSpec(const std::vector<ParameterSpec>& specs, const std::string& name) {
    for (const auto& spec : specs)
        if (spec.name == name) return spec;
    throw ParameterError("unknown parameter '" + name + "'");
}

bool holdsType(const ParameterValue& value, ParameterType type) {
    switch (type) {
        case ParameterType::Bool: return std::holds_alternative<bool>(value);
        case ParameterType::Int: return std::holds_alternative<std::int64_t>(value);
        case ParameterType::Double: return std::holds_alternative<double>(value) || std::holds_alternative<std::int64_t>(value);
        case ParameterType::String:
        case ParameterType::Choice: return std::holds_alternative<std::string>(value);
    }
    return false;
}

}  // namespace

const ParameterValue& ParameterValues::valueOrDefault(const std::vector<ParameterSpec>& specs,
                                                      const std::string& name) const {
    const ParameterSpec& spec = findSpec(specs, name);
    auto it = values_.find(name);
    const ParameterValue& value = it == values_.end() ? spec.default_value : it->second;
    if (!holdsType(value, spec.type))
        throw ParameterError("parameter '" + name + "' must be of type " + toString(spec.type));
    return value;
}

bool ParameterValues::getBool(const std::vector<ParameterSpec>& specs, const std::string& name) const {
    return std::get<bool>(valueOrDefault(specs, name));
}
std::int64_t ParameterValues::getInt(const std::vector<ParameterSpec>& specs, const std::string& name) const {
    return std::get<std::int64_t>(valueOrDefault(specs, name));
}
double ParameterValues::getDouble(const std::vector<ParameterSpec>& specs, const std::string& name) const {
    const ParameterValue& value = valueOrDefault(specs, name);
    if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
    return std::get<double>(value);
}
std::string ParameterValues::getString(const std::vector<ParameterSpec>& specs, const std::string& name) const {
    return std::get<std::string>(valueOrDefault(specs, name));
}

void validate(const std::string& component, const std::vector<ParameterSpec>& specs, const ParameterValues& values) {
    for (const auto& [name, value] : values.all()) {
        const ParameterSpec* spec = nullptr;
        for (const auto& s : specs)
            if (s.name == name) spec = &s;
        const std::string where = component + ": parameter '" + name + "'";
        if (!spec) throw ParameterError(where + " does not exist");
        if (!holdsType(value, spec->type)) throw ParameterError(where + " must be of type " + toString(spec->type));
        if (spec->type == ParameterType::Int || spec->type == ParameterType::Double) {
            const double v = std::holds_alternative<double>(value) ? std::get<double>(value)
                                                                   : static_cast<double>(std::get<std::int64_t>(value));
            if (!std::isfinite(v)) throw ParameterError(where + " must be a finite number");
            if (spec->minimum && v < *spec->minimum)
                throw ParameterError(where + " = " + formatParameterValue(value) + " is below its minimum " +
                                     formatParameterValue(*spec->minimum) + " " + spec->unit);
            if (spec->maximum && v > *spec->maximum)
                throw ParameterError(where + " = " + formatParameterValue(value) + " is above its maximum " +
                                     formatParameterValue(*spec->maximum) + " " + spec->unit);
        }
        if (spec->type == ParameterType::Choice &&
            std::find(spec->choices.begin(), spec->choices.end(), std::get<std::string>(value)) == spec->choices.end()) {
            std::string options;
            for (const auto& c : spec->choices) options += (options.empty() ? "" : ", ") + c;
            throw ParameterError(where + " = '" + std::get<std::string>(value) + "' is not one of: " + options);
        }
    }
}

ParameterValue parseParameterValue(const ParameterSpec& spec, const std::string& text) {
    const std::string where = "parameter '" + spec.name + "'";
    switch (spec.type) {
        case ParameterType::Bool:
            if (text == "true" || text == "1" || text == "on" || text == "yes") return true;
            if (text == "false" || text == "0" || text == "off" || text == "no") return false;
            throw ParameterError(where + ": '" + text + "' is not true or false");
        case ParameterType::Int: {
            std::int64_t v = 0;
            auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec != std::errc() || ptr != text.data() + text.size())
                throw ParameterError(where + ": '" + text + "' is not an integer");
            return v;
        }
        case ParameterType::Double: {
            double v = 0;
            auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
                throw ParameterError(where + ": '" + text + "' is not a finite number");
            return v;
        }
        case ParameterType::String:
        case ParameterType::Choice: return text;
    }
    return text;
}

std::string formatParameterValue(const ParameterValue& value) {
    if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
    if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
    if (const auto* d = std::get_if<double>(&value)) {
        std::ostringstream out;
        out << *d;
        return out.str();
    }
    return std::get<std::string>(value);
}

ParameterValues parseParameterPairs(const std::vector<std::string>& pairs, const std::vector<ParameterSpec>& specs,
                                    const std::string& component) {
    ParameterValues values;
    for (const auto& pair : pairs) {
        const auto equals = pair.find('=');
        if (equals == std::string::npos) throw ParameterError("option '" + pair + "' must be name=value");
        const std::string name = pair.substr(0, equals);
        const auto spec = std::find_if(specs.begin(), specs.end(), [&](const auto& s) { return s.name == name; });
        if (spec == specs.end()) {
            std::string known;
            for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
            throw ParameterError(component + " has no option '" + name + "'" +
                                 (known.empty() ? " (it takes none)" : " (options: " + known + ")"));
        }
        values.set(name, parseParameterValue(*spec, pair.substr(equals + 1)));
    }
    return values;
}

}  // namespace mrc::plugin
