// Bad inputs, one row each: a small scene (written to a fresh folder) or a --set override of a
// configuration of the source tree, the exit code (2: bad input, nothing run) and what the message
// must name: the file, the line, the key, the bad value and the limit. Each row is run twice, by
// `check` and by `run --out`, and the run must leave no output folder behind.
#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cli/cli_support.hpp"

namespace shearbox::test {
namespace {

// A valid scene: two grains resting apart on a floor.
const std::string base_scene = R"([simulation]
time_step = 1e-5
gravity = [0.0, 0.0]

[[materials]]
name = "grain"
density = 1607.0

[[materials]]
name = "wall"

[[interactions]]
between = ["grain", "grain"]
kn = 20000.0
eta_n = 7.1
mu = 0.5

[[interactions]]
between = ["grain", "wall"]
kn = 30000.0

[[walls]]
name = "floor"
from = [0.0, 0.0]
to = [0.01, 0.0]
material = "wall"

[[grains]]
kind = "single"
material = "grain"
radius = 0.5e-3
position = [0.002, 0.001]

[[grains]]
kind = "single"
material = "grain"
radius = 0.5e-3
position = [0.004, 0.001]

[[stages]]
duration = 1e-3
)";

struct BadInput {
  std::string name;
  std::vector<std::pair<std::string, std::string>> edits;  // on base_scene: replace first with second
  std::string config;                  // instead of a scene: a file of the source tree ("" for none)
  std::vector<std::string> overrides;  // --set values
  std::vector<std::string> expect;     // substrings; "{file}" the config as given, "{line:TEXT}" the
                                       // number of the config's first line holding TEXT
  int exit_code = 2;
};

void PrintTo(const BadInput& row, std::ostream* os) { *os << row.name; }  // not the bytes of the row

std::string scene_text(const BadInput& row) {
  std::string text = base_scene;
  for (const auto& [from, to] : row.edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << row.name << ": the base scene has no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

std::string expand(std::string pattern, const std::string& file, const std::string& text) {
  for (std::size_t at; (at = pattern.find("{file}")) != std::string::npos;) pattern.replace(at, 6, file);
  for (std::size_t at; (at = pattern.find("{line:")) != std::string::npos;) {
    const std::size_t end = pattern.find('}', at);
    const std::string needle = pattern.substr(at + 6, end - at - 6);
    const int line = line_holding(text, needle);
    EXPECT_GT(line, 0) << "no line holds '" << needle << "'";
    pattern.replace(at, end - at + 1, std::to_string(line));
  }
  return pattern;
}

const std::string paper = "configs/paper.toml";
const std::string settling = "examples/settling-bed.toml";

const std::vector<BadInput> rows = {
    {"unknown_key_with_suggestion", {{"time_step = 1e-5", "time_stpe = 1e-5"}}, "", {},
     {"{file}:{line:time_stpe}: 'simulation.time_stpe': is not a known key (did you mean 'time_step'?)"}},
    {"unknown_key_by_set", {}, settling, {"output.intervall=0.1"},
     {"{file}:{line:[output]}: 'output.intervall': is not a known key (did you mean 'interval'?)",
      "--set output.intervall=0.1"}},
    {"wrong_type_string_for_number", {{"time_step = 1e-5", "time_step = \"fast\""}}, "", {},
     {"{file}:{line:time_step}: 'simulation.time_step': must be a number, got a string (\"fast\")"}},
    {"wrong_type_by_set", {}, paper, {"shear_box.width=wide"},
     {"{file}:{line:width =}: 'shear_box.width': must be a number, got a string (\"wide\")", "--set shear_box.width=wide"}},
    {"missing_time_step", {{"time_step = 1e-5\n", ""}}, "", {},
     {"{file}:{line:[simulation]}: 'simulation.time_step': is missing: a number greater than 0 is required"}},
    {"zero_radius", {{"radius = 0.5e-3", "radius = 0.0"}}, "", {},
     {"{file}:{line:radius}: 'grains[0].radius': is 0, must be greater than 0"}},
    {"negative_radius_shear_box", {}, paper, {"shear_box.radius=-1e-3"},
     {"{file}:{line:radius =}: 'shear_box.radius': is -0.001, must be greater than 0"}},
    {"zero_density", {{"density = 1607.0", "density = 0.0"}}, "", {},
     {"{file}:{line:material = \"grain\"}: 'grains[0].material': material \"grain\" has density 0 (materials[0].density, "
      "line {line:density}): grains need a density greater than 0"}},
    {"zero_density_shear_box", {}, paper, {"materials.0.density=0"},
     {"{file}:{line:density =}: 'materials[0].density': is 0 for \"grain\"", "must be greater than 0"}},
    {"negative_density", {{"density = 1607.0", "density = -1607.0"}}, "", {},
     {"{file}:{line:density}: 'materials[0].density': is -1607, must be at least 0"}},
    {"zero_kn", {{"kn = 20000.0", "kn = 0"}}, "", {},
     {"{file}:{line:kn = 0}: 'interactions[0].kn': is 0, must be greater than 0"}},
    {"negative_kn_by_set", {}, settling, {"interactions.1.kn=-5"},
     {"{file}:{line:kn = 30000}: 'interactions[1].kn': is -5, must be greater than 0 (given by --set interactions.1.kn=-5)"}},
    {"negative_time_step", {{"time_step = 1e-5", "time_step = -1e-5"}}, "", {},
     {"{file}:{line:time_step}: 'simulation.time_step': is -1e-05, must be greater than 0"}},
    {"zero_time_step_by_set", {}, paper, {"simulation.time_step=0"},
     {"{file}:{line:time_step =}: 'simulation.time_step': is 0, must be greater than 0 (given by --set simulation.time_step=0)"}},
    {"negative_eta_n", {{"eta_n = 7.1", "eta_n = -7.1"}}, "", {},
     {"{file}:{line:eta_n}: 'interactions[0].eta_n': is -7.1, must be at least 0"}},
    {"negative_mu", {{"mu = 0.5", "mu = -0.5"}}, "", {},
     {"{file}:{line:mu =}: 'interactions[0].mu': is -0.5, must be at least 0"}},
    {"negative_mu_by_set", {}, paper, {"interactions.1.mu=-0.5"},
     {"{file}:{line:mu = 0.5}: 'interactions[1].mu': is -0.5, must be at least 0 (given by --set interactions.1.mu=-0.5)"}},
    {"zero_length_wall", {{"to = [0.01, 0.0]", "to = [0.0, 0.0]"}}, "", {},
     {"{file}:{line:to =}: 'walls[0].to': equals 'from' ([0, 0]): a wall must have a length greater than 0"}},
    {"box_too_narrow", {}, paper, {"shear_box.width=0.005"},
     {"{file}:{line:width =}: 'shear_box.width': is 0.005 m, must be at least 10 of the largest grain diameters, 0.01 m"}},
    {"too_many_grains_for_box", {}, paper, {"shear_box.grain_count=100000"},
     {"{file}:{line:grain_count}: 'shear_box.grain_count': is 100000", "more than the 0.5"}},
    {"too_many_grains_for_region", {}, settling, {"grains.0.count=3000"},
     {"{file}:{line:count =}: 'grains[0].count': is 3000, but only", "grains fit in the region"}},
    {"overlapping_single_grains", {{"position = [0.004, 0.001]", "position = [0.0025, 0.001]"}}, "", {},
     {"{file}:{line:[0.0025, 0.001]}: 'grains[1]': grains 0 (grains[0], line {line:[0.002, 0.001]}) and 1 overlap by "
      "0.0005 m",
      "must not overlap (limit 0 m)"}},
    {"unknown_material", {{"material = \"wall\"", "material = \"wal\""}}, "", {},
     {"{file}:{line:\"wal\"}: 'walls[0].material': names the material \"wal\", which no [[materials]] table defines "
      "(did you mean \"wall\"?)"}},
    {"unknown_grain_material_shear_box", {}, paper, {"shear_box.grain_material=grian"},
     {"{file}:{line:[shear_box]}: 'shear_box.grain_material': names the material \"grian\", which no [[materials]] "
      "table defines (did you mean \"grain\"?) (given by --set shear_box.grain_material=grian)"}},
    {"bad_set_form", {}, paper, {"shear_box.width"}, {"'shear_box.width': must have the form section.key=value"}},
    {"guards_overlap_fraction_zero", {}, settling, {"guards.max_overlap_fraction=0"},
     {"'guards.max_overlap_fraction': is 0, must be greater than 0 and at most 2"}},
    {"guards_domain_malformed", {}, settling, {"guards.domain=[0.0, 1.0, 0.02]"},
     {"'guards.domain': has 3 numbers, must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0"}},
    {"step_beyond_stability_limit", {}, paper, {"simulation.time_step=1e-3"},
     {"{file}:{line:time_step =}: 'simulation.time_step': is beyond the stability limit",
      "dt must be below 0.0001096 s (asked 0.001 s"}},
    {"explicit_scheme_at_paper_step", {}, paper, {"integrator.scheme=explicit"},
     {"'simulation.time_step': is beyond the stability limit", "explicit dashpots",
      "dt must be below 1.172e-05 s (asked 0.0001 s", "the implicit scheme takes this step",
      "integrator.stability_limit = \"warn\" runs it anyway"}},
    // Found by the fuzzer: random placement with a radius the reader refuses must not go on to divide by it.
    {"random_grains_zero_radius", {}, settling, {"grains.0.radius=0"},
     {"'grains[0].radius': is 0, must be greater than 0"}},
    {"stability_limit_unknown_word", {}, paper, {"integrator.stability_limit=ignore"},
     {"{file}:{line:[integrator]}: 'integrator.stability_limit': is \"ignore\", must be one of \"refuse\", \"warn\" "
      "(given by --set integrator.stability_limit=ignore)"}},
    {"neighbor_skin_max_below_skin", {}, paper, {"neighbor.skin=2e-4", "neighbor.skin_max=1e-4"},
     {"'neighbor.skin_max': is 0.0001, must be at least 0.0002 (given by --set neighbor.skin_max=1e-4)"}},
    {"neighbor_rebuild_interval_zero", {}, paper, {"neighbor.rebuild_interval=0"},
     {"'neighbor.rebuild_interval': is 0, must be between 1 and 1e+09 (given by --set neighbor.rebuild_interval=0)"}},
    // A radius passed as positive once made every energy NaN mid-run (exit 1, files half written).
    {"huge_radius", {}, settling, {"grains.0.radius=1e200"},
     {"'grains[0].radius': is 1e+200, must be greater than 0 and at most 1000"}},
    {"radius_no_grain_fits", {}, settling, {"grains.0.radius=0.1"},
     {"'grains[0].count': is 300, but no grain of radius 0.1 m", "lower the radius"}},
    {"grain_count_zero", {}, paper, {"shear_box.grain_count=0"},
     {"'shear_box.grain_count': is 0, must be greater than 0 and at most 1e+08"}},
    {"lid_stress_negative", {}, "configs/normal-load.toml", {"shear_box.lid.normal_stress=-1000"},
     {"'shear_box.lid.normal_stress': is -1000, must be greater than 0 (given by --set"}},
    {"lid_stress_without_a_lid", {}, paper, {"shear_box.lid.normal_stress=1000"},
     {"'shear_box.lid.normal_stress': is 1000 Pa, but no lid loads the bed (shear_box.lid.mode is \"none\")",
      "(given by --set shear_box.lid.normal_stress=1000)"}},
    {"unknown_table_by_set", {}, settling, {"nosuch.key=1"},
     {"'nosuch': is not a known key here (given by --set nosuch.key=1)"}},
    // The name is the default results folder: a path there would write (and with --force empty) another.
    {"name_empty", {}, settling, {"simulation.name=\"\""}, {"'simulation.name': is \"\": a name must be non-empty"}},
    {"name_a_path", {}, settling, {"simulation.name=\"../elsewhere\""},
     {"'simulation.name': is \"../elsewhere\"", "hold no '/'"}},
    // Found by the fuzzer: a [[shear_box]] array instead of the [shear_box] table was read as a table.
    {"shear_box_as_array_of_tables", {{"[[stages]]", "[[shear_box]]\nwidth = 0.05\n\n[[stages]]"}}, "", {},
     {"{file}:", "'shear_box': must be a table ([shear_box]), got"}},
};

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, RefusedWithItsMessageAndNothingWritten) {
  const BadInput& row = GetParam();
  ScratchDir dir;
  std::string file, text;
  if (row.config.empty()) {
    file = "scene.toml";  // relative to the folder the program runs in
    text = scene_text(row);
    write_text(dir / file, text);
  } else {
    file = std::string(SHEARBOX_SOURCE_DIR) + "/" + row.config;
    text = read_text(file);
  }
  std::vector<std::string> set;
  for (const std::string& o : row.overrides) set.insert(set.end(), {"--set", o});

  std::vector<std::string> check{"check", file};
  check.insert(check.end(), set.begin(), set.end());
  const ProgramResult checked = run_program(check, dir.path());
  EXPECT_EQ(checked.exit_code, row.exit_code) << checked.output;
  for (const std::string& e : row.expect) {
    const std::string want = expand(e, file, text);
    EXPECT_NE(checked.output.find(want), std::string::npos) << "missing: " << want << "\nin:\n" << checked.output;
  }

  // `run` refuses the same way before it writes anything.
  std::vector<std::string> run{"run", file, "--out", (dir / "out").string(), "--quiet"};
  run.insert(run.end(), set.begin(), set.end());
  const ProgramResult ran = run_program(run, dir.path());
  EXPECT_EQ(ran.exit_code, row.exit_code) << ran.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "a refused run created its output folder";
  EXPECT_FALSE(std::filesystem::exists(dir / "results"));
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputTest, ::testing::ValuesIn(rows),
                         [](const ::testing::TestParamInfo<BadInput>& p) { return p.param.name; });

TEST(BadInput, MissingFile) {
  ScratchDir dir;
  for (const std::vector<std::string>& args : {std::vector<std::string>{"check", "no-such-scene.toml"},
                                               std::vector<std::string>{"run", "no-such-scene.toml", "--out", "out"}}) {
    const ProgramResult r = run_program(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("no-such-scene.toml: no such file"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
}

TEST(BadInput, InvalidTomlNamesItsLine) {
  ScratchDir dir;
  write_text(dir / "broken.toml", "[simulation]\ntime_step = 1e-4\n[[materials]\nname = \"grain\"\n");
  const ProgramResult r = run_program({"check", "broken.toml"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.toml:3: not valid TOML"), std::string::npos) << r.output;
}

TEST(BadInput, CheckListsEveryProblemAtOnce) {
  ScratchDir dir;
  BadInput row{"several",
               {{"time_step = 1e-5", "time_stpe = 1e-5"},   // unknown key, and time_step missing
                {"to = [0.01, 0.0]", "to = [0.0, 0.0]"},    // zero-length wall
                {"material = \"wall\"", "material = \"wal\""},  // unknown material
                {"radius = 0.5e-3", "radius = -0.5e-3"},    // negative radius
                {"mu = 0.5", "mu = -1"}}};                  // negative friction
  write_text(dir / "several.toml", scene_text(row));
  const ProgramResult r = run_program({"check", "several.toml"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::istringstream lines(r.output);
  int problems = 0;
  for (std::string line; std::getline(lines, line);) problems += line.rfind("several.toml:", 0) == 0;
  EXPECT_EQ(problems, 6) << r.output;
  for (const char* key : {"'simulation.time_step'", "'simulation.time_stpe'", "'walls[0].to'", "'walls[0].material'",
                          "'grains[0].radius'", "'interactions[0].mu'"})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
}

TEST(BadInput, ValidSceneIsAccepted) {  // the table's base scene itself is fine
  ScratchDir dir;
  write_text(dir / "scene.toml", base_scene);
  const ProgramResult r = run_program({"check", "scene.toml"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Asked for, a step beyond the limit runs, and says so on stderr and in summary.json.
TEST(BadInput, StepBeyondTheLimitRunsWhenTheSceneSaysWarn) {
  ScratchDir dir;
  write_text(dir / "scene.toml", base_scene);
  const std::vector<std::string> run = {"run", "scene.toml", "--out", "out", "--quiet", "--set", "simulation.time_step=1e-4",
                                        "--set", "integrator.scheme=explicit"};
  const ProgramResult refused = run_program(run, dir.path());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  std::vector<std::string> warned = run;
  warned.insert(warned.end(), {"--set", "integrator.stability_limit=warn"});
  const ProgramResult r = run_program(warned, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: simulation.time_step is beyond the stability limit"), std::string::npos) << r.output;
  EXPECT_NE(read_text(dir / "out" / "summary.json").find("\"within_limit\": false"), std::string::npos);
}

// A shorter shear than the snapshot list (a reduced run by --set) runs, and names the snapshots
// it leaves out; the paper's own list raises nothing.
TEST(BadInput, SnapshotsBeyondTheShearAreNamed) {
  ScratchDir dir;
  const std::string paper_config = std::string(SHEARBOX_SOURCE_DIR) + "/configs/paper.toml";
  const ProgramResult shorter = run_program({"check", paper_config, "--set", "shear_box.shear_distance=2.2e-3"}, dir.path());
  EXPECT_EQ(shorter.exit_code, 0) << shorter.output;
  EXPECT_NE(shorter.output.find("paper.toml: warning: shear_box.record.snapshots_at: 0.00237, 0.004 m are beyond "
                                "shear_box.shear_distance, 0.0022 m: no snapshot is taken there"),
            std::string::npos)
      << shorter.output;
  const ProgramResult full = run_program({"check", paper_config}, dir.path());
  EXPECT_EQ(full.exit_code, 0) << full.output;
  EXPECT_EQ(full.output.find("warning"), std::string::npos) << full.output;
}

TEST(BadInput, NonEmptyOutputFolderIsRefusedWithoutForce) {
  ScratchDir dir;
  write_text(dir / "scene.toml", base_scene);
  const ProgramResult first = run_program({"run", "scene.toml", "--out", "out", "--quiet"}, dir.path());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  write_text(dir / "out" / "summary.json", "an old run's");
  const ProgramResult r = run_program({"run", "scene.toml", "--out", "out", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "out" / "summary.json"), "an old run's");
  // A results folder's contents are replaced with --force.
  const ProgramResult forced = run_program({"run", "scene.toml", "--out", "out", "--quiet", "--force"}, dir.path());
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_NE(read_text(dir / "out" / "summary.json"), "an old run's");
}

// The program refused (exit code 2) and said `message`.
void expect_refused(const ProgramResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "missing: " << message << "\nin:\n" << r.output;
}

// --force replaces what shearbox wrote, nothing else: not the configuration being run, not a
// user's files, and the refusal names the file and deletes nothing.
TEST(BadInput, ForceKeepsAFolderThatIsNotAResultsFolder) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "project");
  write_text(dir / "project" / "scene.toml", base_scene);
  write_text(dir / "project" / "notes.txt", "precious");
  expect_refused(run_program({"run", "project/scene.toml", "--out", "project", "--quiet", "--force"}, dir.path()),
                 "is not a shearbox output");
  EXPECT_EQ(read_text(dir / "project" / "notes.txt"), "precious");
  EXPECT_EQ(read_text(dir / "project" / "scene.toml"), base_scene);
}

TEST(BadInput, OutputFolderThatCannotBeMadeIsNamed) {
  ScratchDir dir;
  write_text(dir / "scene.toml", base_scene);
  write_text(dir / "afile", "");
  expect_refused(run_program({"run", "scene.toml", "--out", "afile/sub", "--quiet"}, dir.path()),
                 "output folder 'afile/sub' cannot be created");
}

// A series runs each seed or stress into a folder of its own: given twice, two runs would write
// one folder at once. Refused before anything runs.
TEST(BadInput, ASeriesThatNamesARunTwiceIsRefused) {
  ScratchDir dir;
  const std::string config = std::string(SHEARBOX_SOURCE_DIR) + "/configs/";
  expect_refused(run_program({"run", config + "paper.toml", "--seeds", "3,1,3", "--out", "e"}, dir.path()),
                 "--seeds '3,1,3': seed 3 is given twice");
  expect_refused(run_program({"run", config + "paper.toml", "--seeds", "-1", "--out", "e"}, dir.path()),
                 "'-1' is not a count");
  expect_refused(
      run_program({"sweep", config + "normal-load.toml", "--normal-stress", "1,2,1.0000001", "--out", "s"}, dir.path()),
      "1 and 1.0000001 kPa would both run into sigma_1kPa/");
  expect_refused(run_program({"sweep", config + "normal-load.toml", "--normal-stress", "1", "--self-weight", "nosuch",
                              "--out", "s"},
                             dir.path()),
                 "--self-weight 'nosuch': no finished run there");
  EXPECT_FALSE(std::filesystem::exists(dir / "e"));
  EXPECT_FALSE(std::filesystem::exists(dir / "s"));
}

TEST(BadInput, AFolderOrAGeneralSceneWhereAConfigurationIsNeededIsNamed) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "configs");
  expect_refused(run_program({"check", "configs"}, dir.path()), "configs: is a folder, not a configuration file");
  expect_refused(run_program({"sweep", std::string(SHEARBOX_SOURCE_DIR) + "/" + settling, "--normal-stress", "1",
                              "--out", "s"},
                             dir.path()),
                 "is not a shear-box configuration");
  EXPECT_FALSE(std::filesystem::exists(dir / "s"));
}

// The report of a folder that holds no run: one line naming it, exit 2, as for run's bad input.
TEST(BadInput, ReportOfAFolderWithoutARunSaysSoInOneLine) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "it's empty");
  const ProgramResult r = run_program({"report", "it's empty"}, dir.path());
  expect_refused(r, "shearbox report: it's empty: ");
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "it's empty" / "report"));
}

}  // namespace
}  // namespace shearbox::test
