// rodflow: command-line entry point. Builds the subcommand tree, parses, runs, maps errors to
// exit codes: 0 ok, 1 data or runtime error, 2 usage error.
#include <iostream>

#include "commands.h"
#include "rodflow/common/error.h"
#include "rodflow/version.h"

namespace rodflow::tools {
namespace {
std::string g_command_line;
}
const std::string& command_line() { return g_command_line; }
void notice_line(const std::string& message) { std::cerr << "rodflow: notice: " << message << "\n"; }
}  // namespace rodflow::tools

int main(int argc, char** argv) {
  using namespace rodflow;
  for (int i = 0; i < argc; ++i) {
    if (i) tools::g_command_line += ' ';
    tools::g_command_line += argv[i];
  }
  CLI::App app{"rodflow: DEM of elongated grains, trajectory analysis and the rotation-frustration fit\n"
               "(Pol, Artoni, Richard: Collective alignment controls rotation frustration in granular\n"
               "flows of elongated particles)"};
  app.set_version_flag("--version", std::string("rodflow ") + kVersion);
  app.require_subcommand(1);
  tools::register_clump(app);
  tools::register_inspect(app);
  tools::register_import(app);
  tools::register_bench(app);
  tools::register_analyze(app);
  tools::register_scene(app);
  tools::register_simulate(app);
  tools::register_deck(app);
  tools::register_fit(app);
  tools::register_report(app);
  tools::register_reproduce(app);
  tools::register_export(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const UsageError& e) {
    std::cerr << "rodflow: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rodflow: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
