// rodflow simulate SCENE -o TRAJ.h5: runs a scene file with minimal_dem and streams its
// trajectory (run/simulation.h: guards, checkpoint/resume, the output written under another
// name and renamed into place at the end; docs/trajectory-schema.md, docs/checkpoint.md).
// Prints a one-line summary (or JSON); notices, warnings and progress go to stderr (progress: a
// live line on a terminal, else a line every --progress-interval s; none with --quiet).
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/run/simulation.h"

namespace rodflow::tools {

void register_simulate(CLI::App& root) {
  struct Options {
    std::string scene, output, checkpoint;
    double checkpoint_interval = 0;
    bool resume = false;
    int threads = -1;
    int neighbor_check_every = 1;
    bool json = false;
    std::string author;
    ProgressFlags progress;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("simulate", "Run a scene with minimal_dem and write its trajectory (H5MD)");
  cmd->add_option("scene", opt->scene, "scene file (TOML, see `rodflow scene`)")->required();
  cmd->add_option("-o,--output", opt->output,
                  "trajectory .h5 to write (replaced only when the run ends: an existing file survives a killed run)")
      ->required();
  cmd->add_option("--checkpoint", opt->checkpoint,
                  "checkpoint file (HDF5) written atomically during the run; the trajectory in progress is then "
                  "OUTPUT.partial, renamed to OUTPUT at the end");
  cmd->add_option("--checkpoint-interval", opt->checkpoint_interval,
                  "simulated time between checkpoints (at the next frame boundary; default: 10 output intervals)");
  cmd->add_flag("--resume", opt->resume,
                "continue from --checkpoint (same scene only), keeping the frames of OUTPUT.partial written up to it; "
                "starts from scratch, with a notice, when the checkpoint does not exist");
  cmd->add_option("--threads", opt->threads, "OpenMP threads (default: the scene's threads; 0 = all cores)");
  cmd->add_option("--neighbor-check-every", opt->neighbor_check_every,
                  "check the Verlet list every K steps instead of every step (faster, unsafe for fast grains: "
                  "the skin guard reports it)");
  cmd->add_option("--author", opt->author, "the trajectory's H5MD author (default: $USER)");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  add_progress_options(cmd, opt->progress);
  cmd->callback([opt] {
    run::SimulateOptions o;
    o.scene = opt->scene;
    o.output = opt->output;
    if (!opt->checkpoint.empty()) o.checkpoint = opt->checkpoint;
    if (opt->checkpoint_interval != 0) o.checkpoint_interval = opt->checkpoint_interval;
    o.resume = opt->resume;
    if (opt->threads >= 0) o.threads = opt->threads;
    o.neighbor_check_every = opt->neighbor_check_every;
    o.command_line = command_line();
    o.author = opt->author;
    std::string why;
    if (!o.IsValid(&why)) throw UsageError("simulate: " + why);
    auto meter = std::make_shared<ProgressMeter>(opt->progress.options());
    o.notice = [meter](const std::string& m) { meter->notice("rodflow simulate: " + m); };
    if (meter->mode() != ProgressMode::kQuiet)
      o.progress = [meter](const run::SimulateProgress& p) {
        meter->update([&] {
          char line[256];
          std::snprintf(line, sizeof line, "[%s] t = %.3f / %.3f  %.3g steps/s  ETA %.0f s  max overlap %.2e",
                        p.stage.c_str(), p.time, p.end_time, p.steps_per_second, p.eta_seconds, p.max_overlap);
          return (meter->mode() == ProgressMode::kLines ? "rodflow simulate: " : "") + std::string(line);
        });
      };
    require_input_file(o.scene);
    prepare_output_directory(o.output, notice_line);
    const run::SimulateSummary s = [&] {
      try {
        return run::simulate(o);
      } catch (...) {
        meter->finish();  // the error line must start a clean line
        throw;
      }
    }();
    meter->finish();
    if (opt->json)
      std::cout << run::to_json(s).dump(2) << "\n";
    else
      std::cout << run::one_line(s) << "\n";
  });
}

}  // namespace rodflow::tools
