// A World saved mid-run and loaded into a fresh World of the same configuration steps on
// bit-identically to the original (engine/world_state.hpp).
#include <gtest/gtest.h>

#include <cstring>

#include "engine/world_state.hpp"
#include "paper_constants.hpp"

namespace shearbox {
namespace {

World make_bed() {
  Grains g;
  for (int i = 0; i < 60; ++i) {
    const double x = 1e-3 + 1.05e-3 * double(i % 10), y = 0.6e-3 + 1.05e-3 * double(i / 10);
    g.add({x + 1e-5 * double(i % 3), y}, {1e-3 * double(i % 5), 0.0, 0.1 * double(i % 2)}, 0.5e-3, 1607.0, 0);
  }
  Walls walls;
  walls.push_back(Wall{"floor", {0.0, 0.0}, {0.012, 0.0}, {}, 1});
  walls.push_back(Wall{"left", {0.0, 0.0}, {0.0, 0.02}, {}, 1});
  walls.push_back(Wall{"right", {0.012, 0.0}, {0.012, 0.02}, {0.0, 0.0}, 1});
  WorldSettings s;
  return World(g, walls, test::paper_laws(), s);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(WorldState, RoundTripStepsBitIdentically) {
  World a = make_bed();
  a.run(700);
  ByteWriter out;
  save_world_state(out, a);
  World b = make_bed();
  ByteReader in(out.data());
  load_world_state(in, b);
  EXPECT_TRUE(in.done());
  ByteWriter again;
  save_world_state(again, b);
  EXPECT_EQ(out.data(), again.data());
  a.run(900);
  b.run(900);
  ASSERT_EQ(a.grains().size(), b.grains().size());
  for (std::size_t i = 0; i < a.grains().size(); ++i) {
    EXPECT_TRUE(same_bits(a.grains().pos[i].x, b.grains().pos[i].x));
    EXPECT_TRUE(same_bits(a.grains().pos[i].y, b.grains().pos[i].y));
    EXPECT_TRUE(same_bits(a.grains().vel[i].w, b.grains().vel[i].w));
  }
  EXPECT_TRUE(same_bits(a.ledger().dissipated_slip, b.ledger().dissipated_slip));
  EXPECT_EQ(a.solver_stats().sweeps, b.solver_stats().sweeps);
  ByteWriter sa, sb;
  save_world_state(sa, a);
  save_world_state(sb, b);
  EXPECT_EQ(sa.data(), sb.data());
}

// A step that left its finish to the next is not a state to save: the ledger and the stretches
// lag it. Completing it makes the same state as stepping completely.
TEST(WorldState, PendingFinishIsCompletedBeforeSaving) {
  auto explicit_bed = [] {
    World w = make_bed();
    IntegratorSettings s = w.settings().integrator;
    s.scheme = Scheme::explicit_euler;
    w.set_integrator(s);
    return w;
  };
  World folded = explicit_bed(), stepped = explicit_bed();
  for (int k = 0; k < 50; ++k) folded.step(false), stepped.step();
  EXPECT_TRUE(stepped.last_step_finite());
  EXPECT_GT(stepped.ledger().dissipated(), 0.0);
  ByteWriter refused;
  EXPECT_THROW(save_world_state(refused, folded), std::logic_error);
  folded.complete_step();
  ByteWriter a, b;
  save_world_state(a, folded);
  save_world_state(b, stepped);
  EXPECT_EQ(a.data(), b.data());
  // Switching the scheme completes it too.
  folded.step(false);
  stepped.step();
  folded.set_integrator(IntegratorSettings{});
  EXPECT_TRUE(folded.step_complete());
  EXPECT_EQ(0, std::memcmp(&folded.ledger(), &stepped.ledger(), sizeof(EnergyLedger)));
}

TEST(WorldState, TruncatedDataThrows) {
  World a = make_bed();
  a.run(10);
  ByteWriter out;
  save_world_state(out, a);
  World b = make_bed();
  ByteReader in(std::string_view(out.data()).substr(0, out.data().size() / 2));
  EXPECT_THROW(load_world_state(in, b), std::runtime_error);
}

}  // namespace
}  // namespace shearbox
