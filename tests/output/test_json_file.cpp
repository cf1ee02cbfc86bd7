#include "output/json_file.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace shearbox {
namespace {

using nlohmann::json;
using test::read_text;
using test::ScratchDir;

TEST(JsonFile, PrettyAndRoundTrips) {
  ScratchDir dir;
  const auto path = dir / "summary.json";
  const json value = {{"config", "paper"}, {"dt_s", 1e-4}, {"walls", {{{"name", "floor"}, {"index", 0}}}},
                      {"x", 0.1 + 0.2}};
  write_json_atomically(path, value);
  const std::string text = read_text(path);
  EXPECT_EQ(text, value.dump(2) + "\n");
  EXPECT_NE(text.find("\n  \"config\": \"paper\""), std::string::npos) << text;
  EXPECT_EQ(json::parse(text), value);
  EXPECT_EQ(json::parse(text)["x"].get<double>(), 0.1 + 0.2);
}

TEST(JsonFile, NonFiniteIsRefusedNamingKeyPath) {
  ScratchDir dir;
  const auto path = dir / "summary.json";
  write_json_atomically(path, json{{"ok", true}});
  const std::string before = read_text(path);
  json bad = {{"energy_budget", {{"shear", {{"errors", {0.1, std::numeric_limits<double>::quiet_NaN()}}}}}}};
  try {
    write_json_atomically(path, bad);
    FAIL() << "NaN accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("energy_budget.shear.errors[1]"), std::string::npos) << what;
    EXPECT_NE(what.find("summary.json"), std::string::npos) << what;
  }
  EXPECT_THROW(write_json_atomically(path, json{{"inf", std::numeric_limits<double>::infinity()}}),
               std::runtime_error);
  EXPECT_EQ(read_text(path), before);
}

}  // namespace
}  // namespace shearbox
