#pragma once
// The shear box of DESIGN.md section 2, as a scenario built on the engine: a lower box (floor,
// two walls, one lip) that moves, an upper box (two walls, one lip) that stays, the shear plane
// between them. Every dimension is configurable; the defaults are the paper's.
//
//   y  |  |                      |      upper box: walls x = 0 and x = W from P to H
//   P  |==+                      +==    shear plane at y = P; lips of length L close the gaps
//   0  |  +----------------------+      lower box: floor and walls up to P; moves in +x (or -x)
//         0                      W
#include <cstdint>
#include <cstddef>
#include <string>
#include <vector>

#include "scene/config_reader.hpp"
#include "scene/scene.hpp"

namespace shearbox {

// A loading lid: a rigid horizontal wall on the upper bed, moved only vertically by a servo.
struct LidSpec {
  enum class Mode { none, stress, height };
  Mode mode = Mode::none;          // stress: holds normal_stress; height: holds the height reached
  double normal_stress = 0.0;      // Pa, the target (the lid's force over the box width)
  double loading_time = 0.3;       // s between consolidation and shear, the lid pressing down
  double stiffness_number = 1000;  // keep kn/(sigma L) at least this by scaling every stiffness
  bool scale_stiffness = true;
  double servo_gain = 0.5;         // at most this fraction of the force error is corrected a step (< 1)
  double max_speed = 0.05;         // m/s, the lid's speed limit
  // Set when the scene is built: how the constants were scaled (1: not).
  double stiffness_scale = 1.0;
};

struct ShearBoxSpec {
  double width = 0.060;          // m, inner width W
  double shear_plane = 0.024;    // m, height P of the shear plane above the floor
  double height = 0.120;         // m, top H of the upper box's walls
  double lip_length = 0.010;     // m, L
  int direction = +1;            // +1: the lower box moves +x; -1: -x (mirror lips)
  std::size_t grain_count = 3000;
  double radius = 0.5e-3;        // m, mean radius
  double radius_spread = 0.0;    // relative half-width of a uniform radius distribution
  double fill_top = 0.120;       // m, top of the region grains are placed in at random
  std::string grain_material = "grain", wall_material = "wall";
  double consolidation = 1.0;    // s under gravity before shear
  double shear_speed = 1e-3;     // m/s of the lower box
  double shear_distance = 4e-3;  // m of shear displacement
  double layer_thickness = 4e-3; // m, bands of the initial layers (snapshot colouring)
  // Recording.
  double record_displacement = 1e-5;  // m of shear between rows (0.01 mm)
  double record_time = 0.01;          // s between rows during consolidation
  std::vector<double> snapshot_at{0.0, 2e-3, 2.37e-3, 4e-3};  // m of shear
  double snapshot_every = 1e-4;       // m of shear (0.1 mm)
  double failure_halfwidth = 1e-4;    // m: dense snapshots from f - this to f + this
  double failure_every = 1e-5;        // m between the dense ones
  double failure_window = 2e-4;       // m: the drop of the critical failure is sought within this
  std::size_t fast_sample_every = 10; // steps between samples of the fastest grains
  std::uint64_t checkpoint_every = 0; // steps between checkpoints (0: only on SIGINT/SIGTERM): docs/checkpoints.md
  LidSpec lid;

  double diameter() const { return 2.0 * radius; }
  // Whether the shear reaches a displacement d, m (to a relative 1e-9: a sum of intervals that
  // should land on the shear distance may pass it by round-off).
  bool shear_reaches(double d) const { return d <= shear_distance * (1.0 + 1e-9); }
};

// The box's stages, in order (loading only with a lid). Their names are also the `stage` column of
// timeseries.csv and the energy budget's stages in summary.json.
inline constexpr const char* kConsolidationStage = "consolidation";
inline constexpr const char* kLoadingStage = "loading";
inline constexpr const char* kShearStage = "shear";

// Wall indices of the box in the scene.
struct ShearBoxWalls {
  std::size_t floor, lower_left, lower_right, lower_lip, upper_left, upper_right, upper_lip;
  std::size_t lid = SIZE_MAX;  // SIZE_MAX: no lid
};

struct ShearBoxScene {
  Scene scene;
  ShearBoxSpec spec;
  ShearBoxWalls walls;
  // What is allowed but probably not meant (a snapshot beyond the shear), each naming the file,
  // the key and the value; `check` and `run` print them (print_warnings), nothing refuses them.
  std::vector<std::string> warnings;
};

// Prints each warning of the box on stderr, one line each.
void print_warnings(const ShearBoxScene& box);

// Reads the [shear_box] table into the spec (problems to the table's diagnostics).
ShearBoxSpec read_shear_box(ConfigTable& table);

// Builds walls, grains (seeded random placement without overlap) and the stages: consolidation,
// loading (with a lid) and shear.
ShearBoxWalls build_shear_box(const ShearBoxSpec& spec, Scene& scene, ConfigTable& table);

// The smallest normal stiffness kn of the scene's contact laws, N/m (infinity without one): the
// stiffness the lid's stress is measured against.
double softest_contact(const Scene& scene);

// Scales every stiffness (dashpots and step to match) so that kn/(sigma L) >= stiffness_number.
void scale_for_load(ShearBoxSpec& spec, Scene& scene);



}  // namespace shearbox
