// --progress-interval S and --quiet, shared by the long-running subcommands (simulate, import,
// reproduce): the progress display they choose (rodflow/common/progress.h).
#include "commands.h"

namespace rodflow::tools {

void add_progress_options(CLI::App* cmd, ProgressFlags& flags) {
  cmd->add_option("--progress-interval", flags.interval,
                  "seconds between progress lines when stderr is not a terminal (a terminal gets a live display)")
      ->capture_default_str();
  cmd->add_flag("--quiet", flags.quiet, "no progress display or lines (notices, warnings and errors still print)");
}

ProgressOptions ProgressFlags::options() const {
  ProgressOptions o;
  o.mode = stderr_progress_mode(quiet);
  o.interval = interval;
  return o;
}

}  // namespace rodflow::tools
