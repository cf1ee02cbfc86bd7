// Every key of a shear-box run's summary.json and every column of its timeseries.csv is in
// docs/outputs.md: a key added to the program without a word for its users fails here.
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace shearbox::test {
namespace {

// The names a document gives in backquotes (`name`), split at dots, so that `lid.mode` counts for
// "lid" and "mode".
std::set<std::string> quoted_names(const std::string& text) {
  std::set<std::string> names;
  for (std::size_t at = text.find('`'); at != std::string::npos;) {
    const std::size_t end = text.find('`', at + 1);
    if (end == std::string::npos) break;
    std::string name = text.substr(at + 1, end - at - 1);
    names.insert(name);
    std::stringstream parts(name);
    for (std::string part; std::getline(parts, part, '.');) names.insert(part);
    at = text.find('`', end + 1);
  }
  return names;
}

// Keys of a JSON object and of the objects inside it (not inside arrays: those are per wall or
// per run, and their keys are listed once). energy_budget's keys are the scene's stage names,
// which the scene chooses: only the keys inside them count.
void collect_keys(const nlohmann::json& j, std::set<std::string>& keys) {
  if (!j.is_object()) return;
  for (const auto& [key, value] : j.items()) {
    keys.insert(key);
    if (key == "energy_budget" && value.is_object())
      for (const auto& [stage, budget] : value.items()) collect_keys(budget, keys);
    else
      collect_keys(value, keys);
  }
}

// The names docs/outputs.md gives.
std::set<std::string> documented_names() {
  return quoted_names(read_text(std::string(SHEARBOX_SOURCE_DIR) + "/docs/outputs.md"));
}

// Every key of the summary.json in `out` is documented; returns how many keys it has.
std::size_t expect_summary_documented(const std::filesystem::path& out, const std::set<std::string>& documented) {
  std::set<std::string> keys;
  collect_keys(nlohmann::json::parse(read_text(out / "summary.json")), keys);
  for (const std::string& key : keys) EXPECT_TRUE(documented.count(key)) << "summary.json key '" << key << "'";
  return keys.size();
}

TEST(OutputsDocumented, EverySummaryKeyAndTimeSeriesColumnOfALidRun) {
  ScratchDir dir;
  const ProgramResult r = run_small_lid_box(dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::set<std::string> documented = documented_names();
  EXPECT_GT(expect_summary_documented(dir / "out", documented), 40u);

  std::istringstream series(read_text(dir / "out" / "timeseries.csv"));
  std::string header;
  std::getline(series, header);
  std::stringstream columns(header);
  int checked = 0;
  for (std::string column; std::getline(columns, column, ',');) {
    if (column.rfind("wall_", 0) == 0) {  // wall_<name>_...: documented once for every wall
      bool known = false;
      for (const std::string suffix : {"_fx_N_per_m", "_fy_N_per_m", "_contacts"})
        known |= column.size() > suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                 documented.count("wall_<name>" + suffix);
      EXPECT_TRUE(known) << "timeseries.csv column '" << column << "'";
      continue;
    }
    ++checked;
    EXPECT_TRUE(documented.count(column)) << "timeseries.csv column '" << column << "'";
  }
  EXPECT_GT(checked, 40);
}

TEST(OutputsDocumented, EverySummaryKeyOfAGeneralScene) {
  ScratchDir dir;
  const ProgramResult r = run_program(
      {"run", std::string(SHEARBOX_SOURCE_DIR) + "/examples/settling-bed.toml", "--out", "out", "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(expect_summary_documented(dir / "out", documented_names()), 20u);
}

}  // namespace
}  // namespace shearbox::test
