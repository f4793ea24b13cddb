// placeholder replaced by the importer work
#include "commands.h"
namespace rodflow::tools {
void register_import(CLI::App& root) { root.add_subcommand("import", "Import dumps of other codes into the rodflow schema")->require_subcommand(1); }
}
