#pragma once
// The paper's experiment as one run: random filling, consolidation under gravity, shear of the
// lower box; every measurement, snapshot and the summary into one results folder
// (docs/outputs.md).
#include "scenarios/scene_run.hpp"
#include "scenarios/shear_box/shear_box.hpp"

namespace shearbox {

// With `resume` (the rest of a checkpoint's payload), continues the run saved in options.out.
RunResult run_shear_box(const ShearBoxScene& box, const RunOptions& options, ByteReader* resume = nullptr);

}  // namespace shearbox
