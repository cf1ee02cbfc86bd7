#include "scenarios/run_guard.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/snapshot_writer.hpp"

namespace shearbox {
namespace {

// A double, or the words "nan", "inf", "-inf" as text: the diagnostic names a bad value openly.
CsvValue value(double x) {
  if (std::isfinite(x)) return x;
  return std::string(std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf");
}

std::string show(double x) { return std::isfinite(x) ? fmt::format("{}", x) : std::get<std::string>(value(x)); }

}  // namespace

std::filesystem::path write_guard_diagnostic(const World& world, const GuardViolation& violation,
                                             const GuardSettings& settings, const std::filesystem::path& out) {
  const std::filesystem::path dir = out / "diagnostic";
  std::filesystem::create_directories(dir);
  const Grains& g = world.grains();
  std::string text = fmt::format(
      "run stopped by a guard\nwhat: {}\nstep: {}\ntime_s: {}\ngrain_ids:", violation.what, violation.step,
      show(world.time()));
  for (std::uint32_t id : violation.grain_ids) text += fmt::format(" {}", id);
  text += fmt::format("\nguards: max_overlap_fraction = {}, domain = [{}, {}, {}, {}] m, check_every = {}\n",
                      settings.max_overlap_fraction, show(settings.xmin), show(settings.ymin), show(settings.xmax),
                      show(settings.ymax), settings.check_every);
  text += "grains concerned (id x_m y_m vx_m_per_s vy_m_per_s spin_rad_per_s radius_m):\n";
  std::size_t listed = 0;
  for (std::size_t i = 0; i < g.size() && listed < 100; ++i)
    if (std::binary_search(violation.grain_ids.begin(), violation.grain_ids.end(), g.id[i])) {
      text += fmt::format("  {} {} {} {} {} {} {}\n", g.id[i], show(g.pos[i].x), show(g.pos[i].y), show(g.vel[i].vx),
                          show(g.vel[i].vy), show(g.vel[i].w), show(g.radius[i]));
      ++listed;
    }
  // The snapshot files of the state; grains with a non-finite value are written with the value
  // spelled out ("nan"), the contacts only if all of them are finite.
  try {
    write_grains_csv(world, dir / "grains.csv");
  } catch (const std::exception&) {
    std::vector<std::size_t> order(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return g.id[a] < g.id[b]; });
    CsvWriter csv(dir / "grains.csv", grains_csv_columns());
    for (std::size_t i : order)
      csv.row({std::int64_t(g.id[i]), value(g.pos[i].x), value(g.pos[i].y), value(g.vel[i].vx), value(g.vel[i].vy),
               value(g.vel[i].w), value(g.radius[i]), std::int64_t(g.tag[i])});
  }
  try {
    write_contacts_csv(world, dir / "contacts.csv");
  } catch (const std::exception& e) {
    text += fmt::format("contacts.csv not written: {}\n", e.what());
  }
  write_file_atomically(dir / "violation.txt", text);
  return dir;
}

void RunGuard::check(const World& world) const {
  const std::optional<GuardViolation> v = check_guards(world, settings_);
  if (!v) return;
  const std::filesystem::path dir = write_guard_diagnostic(world, *v, settings_, out_);
  throw RunGuardError(*v, fmt::format("run stopped by a guard at step {} (t = {} s): {}; diagnostic snapshot in {}",
                                      v->step, show(world.time()), v->what, dir.string()));
}

}  // namespace shearbox
