#include "mrc/plugin/parameters.h"
#include "mrc/util/error.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace mrc::plugin;

namespace {
std::vector<ParameterSpec> specs() {
    return {{"noise_bound_m", ParameterType::Double, "Noise bound", "m", 0.1, 0.0, 10.0},
            {"iterations", ParameterType::Int, "Iterations", "", std::int64_t{100}, 1.0, 1000.0},
            {"mode", ParameterType::Choice, "Mode", "", std::string("fast"), {}, {}, {"fast", "robust"}},
            {"verbose", ParameterType::Bool, "Verbose", "", false}};
}
}  // namespace

TEST(Parameters, DefaultsAndTypedReads) {
    ParameterValues values;
    EXPECT_DOUBLE_EQ(values.getDouble(specs(), "noise_bound_m"), 0.1);
    values.set("iterations", std::int64_t{7});
    EXPECT_EQ(values.getInt(specs(), "iterations"), 7);
    EXPECT_EQ(values.getString(specs(), "mode"), "fast");
    EXPECT_FALSE(values.getBool(specs(), "verbose"));
    EXPECT_THROW(values.getDouble(specs(), "nope"), mrc::ParameterError);
}

TEST(Parameters, ValidationNamesComponentAndParameter) {
    ParameterValues values;
    values.set("noise_bound_m", -1.0);
    try {
        validate("tls-clique", specs(), values);
        FAIL();
    } catch (const mrc::ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("tls-clique: parameter 'noise_bound_m'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("minimum"), std::string::npos);
    }
    ParameterValues nan;
    nan.set("noise_bound_m", std::nan(""));
    EXPECT_THROW(validate("x", specs(), nan), mrc::ParameterError);
    ParameterValues choice;
    choice.set("mode", std::string("turbo"));
    EXPECT_THROW(validate("x", specs(), choice), mrc::ParameterError);
    ParameterValues unknown;
    unknown.set("foo", true);
    EXPECT_THROW(validate("x", specs(), unknown), mrc::ParameterError);
}

TEST(Parameters, ParsingText) {
    const auto s = specs();
    EXPECT_EQ(std::get<double>(parseParameterValue(s[0], "0.25")), 0.25);
    EXPECT_EQ(std::get<std::int64_t>(parseParameterValue(s[1], "12")), 12);
    EXPECT_TRUE(std::get<bool>(parseParameterValue(s[3], "on")));
    EXPECT_THROW(parseParameterValue(s[0], "abc"), mrc::ParameterError);
    EXPECT_THROW(parseParameterValue(s[0], "inf"), mrc::ParameterError);
    EXPECT_THROW(parseParameterValue(s[1], "1.5"), mrc::ParameterError);
}
