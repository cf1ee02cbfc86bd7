// shearbox: 2-D DEM shear tests. `shearbox --help` lists the commands.
// Exit codes: 0 done; 1 failure of the program or machine; 2 bad input (configuration or command
// line: nothing was run); 3 a run stopped by a guard (non-finite value, lost grain, ...).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "engine/guards.hpp"
#include "scenarios/checkpoint.hpp"
#include "scenarios/stop_signals.hpp"
#include "scenarios/usage_error.hpp"
#include "scene/diagnostics.hpp"

int main(int argc, char** argv) {
  using namespace shearbox;
  CLI::App app{"shearbox: Discrete Element Method shear tests of 2-D grain assemblies"};
  app.require_subcommand(0, 1);
  CommandOptions opt;

  CLI::App* run = app.add_subcommand("run", "run a configuration (default: the paper's experiment, configs/paper.toml)");
  run->add_option("config", opt.config, "configuration file (TOML)");
  run->add_option("--out", opt.out, "output folder (default: results/<config name>/)");
  run->add_option("--set", opt.overrides, "override a value: section.key=value (repeatable)");
  run->add_flag("--force", opt.force, "replace the contents of a non-empty output folder");
  run->add_option("--threads", opt.threads, "threads to use (0: all cores, one thread or two chosen as the machine allows; results do not depend on it); with --seeds, realisations at once, one thread each")
      ->check(CLI::Range(0, 1024));
  run->add_flag("--quiet", opt.quiet, "no progress output");
  run->add_option("--seeds", opt.seeds, "run N realisations (or a comma-separated list of seeds)");

  run->add_option("--stop-after-steps", opt.stop_after_steps, "")->group("");  // test hook: as if SIGTERM came

  CLI::App* resume = app.add_subcommand("resume", "continue an interrupted run from DIR/checkpoint.bin (docs/checkpoints.md)");
  resume->add_option("dir", opt.out, "results folder of the interrupted run")->required();
  resume->add_flag("--previous", opt.previous, "start from the previous checkpoint, DIR/checkpoint.prev.bin");
  resume->add_option("--threads", opt.threads, "threads to use (0: all cores, one thread or two chosen as the machine allows; results do not depend on it)")
      ->check(CLI::Range(0, 1024));
  resume->add_flag("--quiet", opt.quiet, "no progress output");
  resume->add_option("--stop-after-steps", opt.stop_after_steps, "")->group("");

  CLI::App* check = app.add_subcommand("check", "validate a configuration without running it");
  check->add_option("config", opt.config, "configuration file (TOML)")->required();
  check->add_option("--set", opt.overrides, "override a value: section.key=value (repeatable)");

  CLI::App* sweep = app.add_subcommand("sweep", "a series of shear tests under normal load (threads, or MPI ranks under mpirun)");
  sweep->add_option("config", opt.config, "shear-box configuration file (TOML)")->required();
  sweep->add_option("--normal-stress", opt.normal_stress, "normal stresses in kPa, comma-separated (e.g. 0.5,1,2,4)")->required();
  sweep->add_option("--seeds", opt.seeds, "realisations per stress: a count or a list of seeds");
  sweep->add_option("--out", opt.out, "output folder (default: results/<config name>-sweep/)");
  sweep->add_option("--set", opt.overrides, "override a value: section.key=value (repeatable)");
  sweep->add_option("--self-weight", opt.self_weight, "a run without lid (e.g. results/paper) to show beside the series");
  sweep->add_flag("--force", opt.force, "replace the contents of a non-empty output folder");
  sweep->add_flag("--quiet", opt.quiet, "no progress output");
  sweep->add_option("--threads", opt.threads, "runs at once on this machine, one thread each (0: one a core; under mpirun one a rank)")
      ->check(CLI::Range(0, 1024));

  CLI::App* report = app.add_subcommand("report", "figures and the paper's claims from a run's results");
  report->add_option("results", opt.out, "results folder of a run")->required();
  report->add_option("--compare", opt.compare, "other results folders to show beside it");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*check) return command_check(opt);
    if (*report) return command_report(opt);
    if (*resume) return command_resume(opt);
    if (*sweep) return command_sweep(opt, argc, argv);
    return command_run(opt);  // `shearbox` alone runs the paper's experiment, like `shearbox run`
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "shearbox: the configuration cannot be used:\n%s", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "shearbox: %s\n", e.what());
    return 2;
  } catch (const CheckpointError& e) {  // missing, truncated, corrupted: nothing was run
    std::fprintf(stderr, "shearbox: %s\n", e.what());
    return 2;
  } catch (const RunInterrupted& e) {  // SIGINT or SIGTERM: a checkpoint was written
    std::fprintf(stderr, "shearbox: %s\n", e.what());
    return e.exit_code();
  } catch (const RunGuardError& e) {  // the step, the grains and the diagnostic snapshot's folder
    std::fprintf(stderr, "shearbox: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shearbox: %s\n", e.what());
    return 1;
  }
}
