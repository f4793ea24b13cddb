// rodflow deck: writes a LIGGGHTS 3.8 input deck for a scene file (io/liggghts_deck.h), so the
// same scene runs under `mpirun -np N liggghts` and its dumps come back through rodflow import.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/common/input_file.h"
#include "rodflow/io/liggghts_deck.h"
#include "rodflow/scene/scene.h"

namespace rodflow::tools {

void register_deck(CLI::App& root) {
  struct Options {
    std::string scene_path, out_dir, name;
    int ranks = 2;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("deck", "Write a LIGGGHTS 3.8 input deck (in.<name> + includes) for a scene file");
  cmd->add_option("scene", opt->scene_path, "scene .toml")->required();
  cmd->add_option("-o,--output", opt->out_dir, "output folder")->required();
  cmd->add_option("--name", opt->name, "deck name: in.<name>, dump.<name>.*.txt (default: the scene file's stem)");
  cmd->add_option("--ranks", opt->ranks, "MPI ranks in the printed command line")->check(CLI::PositiveNumber);
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->callback([opt] {
    require_input_file(opt->scene_path);
    const scene::Scene s = scene::read(opt->scene_path);
    io::DeckOptions options;
    options.name = opt->name.empty() ? std::filesystem::path(opt->scene_path).stem().string() : opt->name;
    options.ranks = opt->ranks;
    const io::Deck deck = io::make_liggghts_deck(s, options);
    prepare_output_directory(std::filesystem::path(opt->out_dir) / deck.main_input, notice_line);
    io::write_deck(deck, opt->out_dir);
    if (opt->json) {
      nlohmann::ordered_json j{{"folder", opt->out_dir}, {"main_input", deck.main_input}, {"dumps", deck.dump_pattern},
                               {"run", "cd " + opt->out_dir + " && " + deck.run_command}};
      j["files"] = nlohmann::json::array();
      for (const auto& f : deck.files) j["files"].push_back(f.first);
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("wrote %zu files to %s; run: cd %s && %s (dumps %s)\n", deck.files.size(), opt->out_dir.c_str(),
                opt->out_dir.c_str(), deck.run_command.c_str(), deck.dump_pattern.c_str());
  });
}

}  // namespace rodflow::tools
