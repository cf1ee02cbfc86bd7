// libFuzzer target: arbitrary bytes as a scene file, through the reading path of `shearbox check`
// (src/cli/commands.cpp command_check): is_shear_box_config, then load_shear_box or load_scene,
// then the stability check. A ConfigError is the expected answer to bad input; anything else that
// escapes (another exception, a crash, a sanitizer report) is a finding.
//
// The bytes are written to a file because that is what the readers take. Two limits keep each
// input cheap without changing what is read: integers above 1000 (grain counts, lattice sizes,
// attempts) are skipped, and a shear box gets at most 200 grains through a --set override, as a
// user would give it. Inputs naming /dev, /proc or /sys (a grain CSV file there) are skipped.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "scenarios/load.hpp"
#include "scenarios/shear_box/shear_box.hpp"
#include "scenarios/world_setup.hpp"
#include "scene/diagnostics.hpp"

namespace {

bool too_big(const toml::node& node) {
  if (const auto* i = node.as_integer()) return i->get() > 1000;
  if (const auto* a = node.as_array()) {
    for (const toml::node& n : *a)
      if (too_big(n)) return true;
  }
  if (const auto* t = node.as_table()) {
    for (auto&& [k, n] : *t)
      if (too_big(n)) return true;
  }
  return false;
}

const std::filesystem::path& scratch() {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("shearbox_fuzz_" + std::to_string(::getpid()) + ".toml");
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shearbox;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const char* path : {"/dev", "/proc", "/sys"})
    if (text.find(path) != std::string_view::npos) return 0;
  std::vector<std::string> overrides;
  try {
    const toml::table table = toml::parse(text);
    if (too_big(table)) return 0;
    if (const auto* box = table["shear_box"].as_table()) {
      const auto* count = box->get("grain_count");
      if (!count || (count->as_integer() && count->as_integer()->get() > 200))
        overrides.push_back("shear_box.grain_count=200");
    }
  } catch (const toml::parse_error&) {
    // Not TOML: the readers must say so with a ConfigError.
  }
  {
    std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
    out.write(text.data(), std::streamsize(text.size()));
  }
  try {
    const Scene scene = is_shear_box_config(scratch()) ? load_shear_box(scratch(), overrides).scene
                                                       : load_scene(scratch(), overrides);
    (void)check_time_step(scene);
  } catch (const ConfigError& e) {
    if (e.diagnostics().empty()) __builtin_trap();  // a refusal must say why
  }
  return 0;
}
