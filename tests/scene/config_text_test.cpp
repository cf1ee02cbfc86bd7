// config.toml's text: every number in its fewest round-trip digits, and a text that parses back
// to the table it was written from (a resumed run reads it).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "scene/config_text.hpp"

namespace shearbox::test {
namespace {

toml::table parse_text(const std::string& text) { return toml::parse(text); }

TEST(ConfigText, NumbersInTheirFewestDigits) {
  toml::table t{{"width", 0.06}, {"radius", 0.5e-3}, {"tolerance", 1e-6}, {"consolidation", 1.0}, {"count", 3000}};
  const std::string text = config_text(t);
  for (const char* line : {"width = 0.06\n", "radius = 0.0005\n", "tolerance = 1e-06\n", "consolidation = 1.0\n",
                           "count = 3000\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "in\n" << text;
  EXPECT_EQ(text.find("0.0599"), std::string::npos) << text;
}

TEST(ConfigText, ParsesBackToTheSameTable) {
  const double tiny = std::numeric_limits<double>::denorm_min(), huge = std::numeric_limits<double>::max();
  toml::table t{
      {"a", 0.1 + 0.2},
      {"b", tiny},
      {"c", huge},
      {"d", -3.0},
      {"e", std::numeric_limits<double>::infinity()},
      {"f", -std::numeric_limits<double>::infinity()},
      {"n", -17},
      {"yes", true},
      {"text", "quote \" backslash \\ newline\n tab\t 'apostrophe' é"},
      {"a key with spaces", 1},
      {"dotted.key", 2},
      {"", 3},
      {"empty", toml::array{}},
      {"nested", toml::array{toml::array{1.5, 2.25}, toml::array{"x"}, toml::table{{"inline", 0.7}}}},
      {"shear_box", toml::table{{"width", 0.06},
                                {"record", toml::table{{"snapshots_at", toml::array{0.0, 2e-3, 2.37e-3, 4e-3}}}},
                                {"lid", toml::table{}}}},
      {"materials", toml::array{toml::table{{"name", "grain"}, {"density", 1607.0}},
                                toml::table{{"name", "wall"}, {"moves", toml::array{toml::table{{"v", 1e-3}}}},
                                            {"box", toml::table{{"h", 0.12}}}}}},
  };
  const std::string text = config_text(t);
  toml::table back;
  ASSERT_NO_THROW(back = parse_text(text)) << text;
  EXPECT_EQ(back, t) << text << "\nread back as\n" << back;
}

TEST(ConfigText, SignOfZeroAndNanKept) {
  const toml::table t{{"z", -0.0}, {"q", std::numeric_limits<double>::quiet_NaN()}};
  const toml::table back = parse_text(config_text(t));
  EXPECT_TRUE(std::signbit(back["z"].value_or(1.0)));
  EXPECT_TRUE(std::isnan(back["q"].value_or(0.0)));
}

}  // namespace
}  // namespace shearbox::test
