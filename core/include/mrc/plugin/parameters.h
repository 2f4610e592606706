// Typed, self-describing parameters of a component (importer option, estimator setting). The CLI
// builds its flags and the studio its editors from these descriptions.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mrc::plugin {

enum class ParameterType { Bool, Int, Double, String, Choice };
const char* toString(ParameterType type);

using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;

struct ParameterSpec {
    std::string name;         // identifier, e.g. "noise_bound_m"
    ParameterType type = ParameterType::Double;
    std::string description;  // one sentence: what it does
    std::string unit;         // "m", "deg", "" when dimensionless
    ParameterValue default_value = 0.0;
    std::optional<double> minimum;  // for Int and Double
    std::optional<double> maximum;
    std::vector<std::string> choices;  // for Choice
};

// Values given for a component's parameters; anything not set takes the spec's default.
class ParameterValues {
public:
    void set(const std::string& name, ParameterValue value) { values_[name] = std::move(value); }
    bool has(const std::string& name) const { return values_.count(name) != 0; }
    const std::map<std::string, ParameterValue>& all() const { return values_; }

    // Typed reads with the default from `specs`; throw ParameterError on a wrong type or unknown name.
    bool getBool(const std::vector<ParameterSpec>& specs, const std::string& name) const;
    std::int64_t getInt(const std::vector<ParameterSpec>& specs, const std::string& name) const;
    double getDouble(const std::vector<ParameterSpec>& specs, const std::string& name) const;
    std::string getString(const std::vector<ParameterSpec>& specs, const std::string& name) const;

private:
    const ParameterValue& valueOrDefault(const std::vector<ParameterSpec>& specs, const std::string& name) const;
    std::map<std::string, ParameterValue> values_;
};

// Checks every given value against its spec (known name, type, range, choice, finite numbers);
// throws ParameterError naming the component and the parameter.
void validate(const std::string& component, const std::vector<ParameterSpec>& specs, const ParameterValues& values);

// Parses "name=value" text (from the command line) into a value of the spec's type.
ParameterValue parseParameterValue(const ParameterSpec& spec, const std::string& text);
std::string formatParameterValue(const ParameterValue& value);

// "name=value" pairs checked against a component's specs; throws ParameterError naming the
// component and, for an unknown name, listing the ones it takes.
ParameterValues parseParameterPairs(const std::vector<std::string>& pairs, const std::vector<ParameterSpec>& specs,
                                    const std::string& component);

}  // namespace mrc::plugin
