// Campaign manifest (issue 5 item 5; docs/campaign.md): the TOML file that lists the cases of a
// reproduction campaign (paper Table 1, Sec. II-III and App. A: the R, mu_p, mu_w, L_y, M_tilde
// series in the CS cell, SS at V_tilde = 0.1, 1, 10, SSH at psi = 42, 47, 52 deg):
//   campaign = "quick"  title = "..."
//   [defaults.scene] / [defaults.analysis] / [defaults.fit]   applied to every case
//   [[case]] name = "..."  preset = "cs"|"ss"|"ssh"  [case.scene] key = value ...   (minimal_dem)
//   [[case]] name = "..."  dumps = ["liggghts/.../dump.txt.gz"]  [case.import] ...  (shipped dump)
//            fit = false (optional: the case is a row of the report but not in the fit of b)
//            replicas = N (optional, simulated cases: N independent realisations, seeds seed .. seed + N - 1)
//            [case.analysis] ...
//            engine = "minimal_dem" | "liggghts", ranks = N (optional, simulated cases: LIGGGHTS on N
//            MPI ranks through `rodflow deck --run`, its dumps imported; docs/campaign.md#engines)
//   [defaults] replicas = N    the replicas of every simulated case that does not set its own
//   [defaults] engine = "...", ranks = N   likewise (ranks: of the LIGGGHTS cases)
//   [defaults.resources] / [case.resources]  cpus = N, time = "H:MM:SS"  (a batch job's resources)
//   [executor.slurm] partition = "...", account = "...", sbatch = ["--qos=...", ...], srun = ["--mpi=pmix"]
// Scene keys are those of `rodflow scene --set` (docs/scene-file.md); analysis, import and fit keys are
// the long options of `rodflow analyze`, `rodflow import liggghts` and `rodflow fit` without the
// leading dashes (`-` or `_`). Unknown keys and wrong types are DataErrors naming the file and key.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rodflow::campaign {

// key = value text pairs, in key order within a table (defaults first, then the case) (value as `--set` / a command-line option takes it).
using Options = std::vector<std::pair<std::string, std::string>>;

// The engine that produces a simulated case's trajectory: minimal_dem (`rodflow simulate`), or
// LIGGGHTS on MPI ranks (the scene's deck written and run by `rodflow deck --run`, its dumps
// brought back by `rodflow import liggghts`).
enum class Engine { kMinimalDem, kLiggghts };
std::string to_string(Engine engine);              // minimal_dem | liggghts
Engine engine_from_string(const std::string& text);  // throws UsageError

// The most MPI ranks a LIGGGHTS case may ask for.
inline constexpr int kMaxRanks = 4096;

// What a case's batch job asks for (--executor slurm): cpus per task and the time limit, as
// sbatch --cpus-per-task and --time take them. Unset: the defaults' value, else the scheduler's.
struct Resources {
  std::optional<int> cpus;    // 1..kMaxCpus; also the simulation's --threads (minimal_dem cases;
                              // a LIGGGHTS case's job asks for `ranks` tasks of one cpu each)
  std::optional<std::string> time;  // sbatch --time: "minutes", "H:MM:SS", "D-HH:MM:SS", ...
};
inline constexpr int kMaxCpus = 1024;

// [executor.slurm]: where the batch jobs go; the command line's --partition, --account,
// --sbatch-arg and --srun-arg add to (partition, account: replace) these.
struct SlurmSettings {
  std::string partition, account;  // empty: the cluster's default
  std::vector<std::string> sbatch;  // further sbatch arguments, each one word ("--qos=long")
  std::vector<std::string> srun;    // further srun arguments of the LIGGGHTS cases ("--mpi=pmix")
};

struct Case {
  std::string name;                         // file stem of the work files: [A-Za-z0-9_.-]+
  bool simulated = true;                    // true: minimal_dem scene; false: shipped dump import
  bool in_fit = true;                       // false: report row only
  std::string preset;                       // simulated: cs | ss | ssh
  Options scene;                            // simulated: defaults.scene then case.scene
  std::vector<std::filesystem::path> dumps;  // shipped dumps, resolved to existing files
  Options import;                           // `rodflow import liggghts` options
  Options analysis;                         // defaults.analysis then case.analysis
  int replicas = 1;                         // realisations (simulated cases; a dump is one)
  Engine engine = Engine::kMinimalDem;      // simulated cases
  int ranks = 1;                            // LIGGGHTS cases: MPI ranks (1..kMaxRanks)
  Resources resources;                      // defaults.resources then case.resources
};

// The most replicas a case may ask for: each one is a full simulation, so 100 replicas cost 100
// times the case (the paper campaign at 100 replicas would be months on one machine), and the
// spread of a mean is known to a few per cent well before that.
inline constexpr int kMaxReplicas = 100;

struct Manifest {
  std::filesystem::path path;
  std::string sha256;  // of the file's bytes
  std::string name;    // campaign
  std::string title;
  Options fit;         // defaults.fit
  Resources resources;  // defaults.resources (the fit and report job's too)
  SlurmSettings slurm;  // executor.slurm
  std::vector<Case> cases;
};

// Where shipped data and manifests live: rodflow::data_directory() (common/data_dir.h:
// $RODFLOW_DATA when set, else <exe>/../share/rodflow; docs/install.md).
std::filesystem::path data_directory();

// Reads and checks a manifest. Dump paths are taken relative to the manifest's folder when they
// exist there, else to data_dir. Throws DataError "<file>: <where>: <what>".
Manifest read_manifest(const std::filesystem::path& path, const std::filesystem::path& data_dir);

// "quick" -> <data_dir>/campaigns/quick.toml; anything ending in .toml (or containing a '/') is a
// path. Throws UsageError when the file does not exist.
std::filesystem::path find_manifest(const std::string& campaign, const std::filesystem::path& data_dir);

// The name of a case's realisation k (1-based): the case's name when it has one replica, else
// "<case>.r<k>" (the stem of its work files and its name in the fit and the report).
std::string realisation_name(const Case& c, int replica);

// Options as command-line arguments: {"strain_kinematic","2"} -> {"--strain-kinematic","2"};
// a "true" flag option gives the flag alone, "false" nothing.
std::vector<std::string> to_arguments(const Options& options);

// Value for key (last one wins), or "" when absent.
std::string option_value(const Options& options, const std::string& key);

}  // namespace rodflow::campaign
