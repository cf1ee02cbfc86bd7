// The integrator decision, measured (docs/integrator.md): 3000 disks settle for 1 s from the
// LAMMPS peer's 50 x 60 square lattice in a 60 mm box with Table 1's constants, under each
// candidate scheme and step. For each it prints whether the bed stayed finite, its packing
// fraction (from the centre of mass height: phi = N pi r^2 / (W * 2 y_cm)), the mean contact
// number, the kinetic energy per N m g d, the Gauss-Seidel sweeps per step and the cost per step.
//
//   build/release/bench/integrator_study [seconds=1.0]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "engine/world.hpp"

using namespace shearbox;

namespace {

constexpr double kR = 0.5e-3, kRho = 1607.0, kWidth = 0.06;

World make_bed(WorldSettings s, double damping_scale) {
  Grains g;
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 50; ++i) g.add({0.6e-3 + 1.2e-3 * i, 0.6e-3 + 1.2e-3 * j}, {}, kR, kRho, 0);
  Walls walls{Wall{.name = "left", .a = {0, 0}, .b = {0, 0.12}, .material = 1},
              Wall{.name = "right", .a = {kWidth, 0}, .b = {kWidth, 0.12}, .material = 1},
              Wall{.name = "floor", .a = {-0.01, 0}, .b = {kWidth + 0.01, 0}, .material = 1}};
  ContactLawTable laws(2);
  laws.set(0, 0, {20000, 5000, 7.10 * damping_scale, 3.55 * damping_scale, 1.0});
  laws.set(0, 1, {30000, 7500, 8.70 * damping_scale, 4.35 * damping_scale, 0.5});
  laws.set(1, 1, {});
  return World(std::move(g), std::move(walls), laws, s);
}

void study(const char* label, Scheme scheme, double dt, int max_sweeps, double damping_scale, double seconds) {
  WorldSettings s;
  s.dt = dt;
  s.integrator.scheme = scheme;
  s.integrator.max_sweeps = max_sweeps;
  s.integrator.tolerance = 1e-9;
  World w = make_bed(s, damping_scale);
  const auto steps = std::uint64_t(std::llround(seconds / dt));
  const auto start = std::chrono::steady_clock::now();
  bool finite = true;
  for (std::uint64_t k = 0; k < steps && finite; ++k) {
    w.step();
    if (k % 1000 == 0)
      for (const Position& p : w.grains().pos)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.y < -0.01 || p.x < -0.01 || p.x > kWidth + 0.01) finite = false;
  }
  const double seconds_per_step = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / double(steps);
  const auto& g = w.grains();
  const double n = double(g.size()), m = kRho * std::numbers::pi * kR * kR;
  double y_cm = 0.0;
  for (const Position& p : g.pos) y_cm += p.y / n;
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < w.pairs().size(); ++k) contacts += w.pairs().active[k];
  for (std::size_t k = 0; k < w.wall_contacts().size(); ++k) contacts += w.wall_contacts().active[k];
  const double phi = n * std::numbers::pi * kR * kR / (kWidth * 2.0 * y_cm);
  const double ke = w.kinetic_energy() / (n * m * 9.81 * 2.0 * kR);
  std::printf("%-34s dt=%-7.2g %-6s phi=%-7.4f z=%-6.3f KE/Nmgd=%-9.2e sweeps/step=%-6.2f us/step=%.1f\n", label, dt,
              finite ? "finite" : "LOST", finite ? phi : NAN, 2.0 * double(w.pairs().size() ? contacts : 0) / n, ke,
              double(w.solver_stats().sweeps) / double(w.solver_stats().steps), 1e6 * seconds_per_step);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 1.0;
  std::printf("3000 disks settling for %g s from a 50 x 60 lattice, Table 1 constants\n", seconds);
  study("explicit, full damping", Scheme::explicit_euler, 1e-4, 1, 1.0, seconds);
  study("explicit, half damping", Scheme::explicit_euler, 1e-4, 1, 0.5, seconds);
  study("explicit, full damping (reference)", Scheme::explicit_euler, 2.5e-5, 1, 1.0, seconds);
  study("explicit, full damping", Scheme::explicit_euler, 1.25e-5, 1, 1.0, seconds);
  study("implicit, 1 sweep (Shardlow)", Scheme::implicit_dashpots, 1e-4, 1, 1.0, seconds);
  study("implicit, 2 sweeps", Scheme::implicit_dashpots, 1e-4, 2, 1.0, seconds);
  study("implicit, 4 sweeps", Scheme::implicit_dashpots, 1e-4, 4, 1.0, seconds);
  study("implicit, 8 sweeps", Scheme::implicit_dashpots, 1e-4, 8, 1.0, seconds);
  study("implicit, converged (1e-9 m/s)", Scheme::implicit_dashpots, 1e-4, 1000, 1.0, seconds);
  study("implicit, converged", Scheme::implicit_dashpots, 2.5e-5, 1000, 1.0, seconds);
  study("implicit, 2 sweeps", Scheme::implicit_dashpots, 2.5e-5, 2, 1.0, seconds);
  return 0;
}
