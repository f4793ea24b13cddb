// rodflow deck: writes a LIGGGHTS 3.8 input deck for a scene file (io/liggghts_deck.h), so the
// same scene runs under `mpirun -np N liggghts` and its dumps come back through rodflow import.
// With --run it also runs the deck there (io/liggghts_run.h: liggghts alone, under mpirun, or under
// srun inside a Slurm job), timed around the launcher; progress lines (the last thermo step) go
// to stderr as for simulate. A campaign's LIGGGHTS case runs this (docs/campaign.md#engines).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/io/liggghts_deck.h"
#include "rodflow/io/liggghts_run.h"
#include "rodflow/scene/scene.h"

namespace rodflow::tools {

void register_deck(CLI::App& root) {
  struct Options {
    std::string scene_path, out_dir, name, launcher, liggghts = "liggghts";
    std::vector<std::string> launcher_args;
    int ranks = 2;
    bool run = false, json = false;
    ProgressFlags progress;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("deck", "Write a LIGGGHTS 3.8 input deck (in.<name> + includes) for a scene file");
  cmd->add_option("scene", opt->scene_path, "scene .toml")->required();
  cmd->add_option("-o,--output", opt->out_dir, "output folder")->required();
  cmd->add_option("--name", opt->name, "deck name: in.<name>, dump.<name>.*.txt (default: the scene file's stem)");
  cmd->add_option("--ranks", opt->ranks, "MPI ranks (the printed command line; --run runs this many)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--run", opt->run,
                "also run the deck in the output folder (its earlier dumps and logs removed first), timed; output "
                "in screen.<name>.txt");
  cmd->add_option("--launcher", opt->launcher,
                  "--run: none | mpirun (mpirun --allow-run-as-root -np RANKS) | srun (srun -n RANKS, in a Slurm "
                  "job); default mpirun for more than one rank, else none");
  cmd->add_option("--launcher-arg", opt->launcher_args,
                  "--run: a further option of the launcher, before -np/-n (repeatable), e.g. --launcher-arg=--mpi=pmix")
      ->allow_extra_args(false);
  cmd->add_option("--liggghts", opt->liggghts, "--run: the LIGGGHTS binary")->capture_default_str();
  cmd->add_flag("--json", opt->json, "print JSON");
  add_progress_options(cmd, opt->progress);
  cmd->callback([opt] {
    require_input_file(opt->scene_path);
    const scene::Scene s = scene::read(opt->scene_path);
    io::DeckOptions options;
    options.name = opt->name.empty() ? std::filesystem::path(opt->scene_path).stem().string() : opt->name;
    options.ranks = opt->ranks;
    const io::Deck deck = io::make_liggghts_deck(s, options);
    io::LaunchOptions launch;
    launch.program = opt->liggghts;
    launch.ranks = opt->ranks;
    launch.launcher = opt->launcher.empty() ? io::default_launcher(opt->ranks) : io::launcher_from_string(opt->launcher);
    launch.launcher_args = opt->launcher_args;
    if (!opt->run && (!opt->launcher.empty() || !opt->launcher_args.empty()))
      throw UsageError("deck: --launcher and --launcher-arg are options of --run");
    std::string why;
    if (opt->run && !launch.IsValid(&why)) throw UsageError("deck: " + why);
    if (opt->run) io::require_liggghts(launch, "deck --run");  // before anything is written
    prepare_output_directory(std::filesystem::path(opt->out_dir) / deck.main_input, notice_line);
    io::write_deck(deck, opt->out_dir);
    std::optional<io::DeckRun> run;
    if (opt->run) {
      auto meter = std::make_shared<ProgressMeter>(opt->progress.options());
      auto progress = [&](std::int64_t step, double seconds) {
        meter->update([&] {
          char line[200];
          const double done = static_cast<double>(step) / static_cast<double>(std::max<std::int64_t>(1, deck.steps));
          std::snprintf(line, sizeof line, "%sLIGGGHTS step %lld / %lld (%.0f%%)  %.0f s  ETA %.0f s",
                        meter->mode() == ProgressMode::kLines ? "rodflow deck: " : "", static_cast<long long>(step),
                        static_cast<long long>(deck.steps), 100 * done, seconds,
                        done > 0 ? seconds * (1 - done) / done : 0.0);
          return std::string(line);
        });
      };
      try {
        run = io::run_deck(deck, opt->out_dir, launch, "deck --run",
                           meter->mode() == ProgressMode::kQuiet ? std::function<void(std::int64_t, double)>() : progress);
      } catch (...) {
        meter->finish();
        throw;
      }
      meter->finish();
      if (run->grain_spheres_inserted >= 0 && run->grain_spheres_inserted != deck.grain_spheres)
        notice_line("LIGGGHTS inserted " + std::to_string(run->grain_spheres_inserted) + " grain spheres of " +
                    std::to_string(deck.grain_spheres) + " (" + run->screen.string() + ")");
    }
    if (opt->json) {
      nlohmann::ordered_json j{{"folder", opt->out_dir}, {"main_input", deck.main_input}, {"dumps", deck.dump_pattern},
                               {"run", "cd " + opt->out_dir + " && " + deck.run_command}};
      j["files"] = nlohmann::json::array();
      for (const auto& f : deck.files) j["files"].push_back(f.first);
      j["steps"] = deck.steps;
      j["grain_spheres"] = deck.grain_spheres;
      j["dt"] = deck.dt;
      j["shear_start"] = deck.shear_start();
      j["dump_frames"] = deck.dump_frames();
      if (run) {
        j["liggghts"] = {{"command", process::command_line(run->argv)},
                         {"launcher", io::to_string(launch.launcher)},
                         {"ranks", launch.ranks},
                         {"wall_seconds", run->wall_seconds},
                         {"core_seconds", run->core_seconds},
                         {"loop_seconds", run->loop_seconds},
                         {"steps", run->steps},
                         {"procs", run->procs},
                         {"grain_spheres_inserted", run->grain_spheres_inserted},
                         {"grain_sphere_steps", static_cast<double>(deck.grain_spheres) * static_cast<double>(run->steps)},
                         {"grain_sphere_steps_per_second", run->rate()},
                         {"dumps_written", run->dumps.size()},
                         {"screen", run->screen.string()},
                         {"log", run->log.string()}};
      }
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("wrote %zu files to %s; run: cd %s && %s (dumps %s)\n", deck.files.size(), opt->out_dir.c_str(),
                opt->out_dir.c_str(), deck.run_command.c_str(), deck.dump_pattern.c_str());
    if (run)
      std::printf("ran `%s` in %s: %lld steps on %d rank(s) in %.1f s (%.1f core-s, %.3g grain-sphere steps/s), %zu "
                  "dump files; output in %s\n",
                  process::command_line(run->argv).c_str(), opt->out_dir.c_str(), static_cast<long long>(run->steps),
                  run->procs, run->wall_seconds, run->core_seconds, run->rate(), run->dumps.size(),
                  run->screen.c_str());
  });
}

}  // namespace rodflow::tools
