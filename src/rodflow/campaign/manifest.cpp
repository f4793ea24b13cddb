// Campaign manifest reading (see manifest.h, docs/campaign.md).
#include "rodflow/campaign/manifest.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <cstdlib>
#include <set>
#include <toml++/toml.h>

#include "rodflow/common/data_dir.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/common/sha256.h"
#include "rodflow/scene/scene.h"

namespace rodflow::campaign {
namespace {

namespace fs = std::filesystem;

// The options of the subcommands a manifest may set (their long names, '-' as '_').
const std::set<std::string> kAnalysisKeys = {"slice",         "bulk",          "shear_start",      "window_start",
                                             "window_strain", "strain_kinematic", "strain_orientation",
                                             "order_parameter", "derivative",   "theta_bins",       "transverse_bin",
                                             "min_bodies",    "min_blocks", "drift_threshold"};
const std::set<std::string> kImportKeys = {"dt",        "spheres_per_clump", "grain_types", "wall_types",
                                           "rigidity_tolerance", "gzip", "units", "diameter",
                                           "gravity",   "density",           "author"};
const std::set<std::string> kFitKeys = {"order_parameter", "loss",      "loss_scale",       "residual",     "fixed_b",
                                        "ci_method",       "bootstrap", "seed",             "keep_drifting", "all_orientations"};
const std::set<std::string> kFlagKeys = {"all_orientations", "keep_drifting"};

std::string normalise_key(std::string k) {
  std::replace(k.begin(), k.end(), '-', '_');
  return k;
}

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
  return std::string(buf, r.ptr);
}

class Reader {
 public:
  explicit Reader(fs::path path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw DataError(path_.string() + ": " + where + ": " + what);
  }

  // A scalar (or, for the command line, an array of scalars joined by commas) as option text.
  std::string value_text(const toml::node& v, const std::string& where, bool for_scene) const {
    if (auto s = v.as_string()) return for_scene ? "\"" + s->get() + "\"" : s->get();
    if (auto i = v.as_integer()) return std::to_string(i->get());
    if (auto f = v.as_floating_point()) return number_text(f->get());
    if (auto b = v.as_boolean()) return b->get() ? "true" : "false";
    if (auto a = v.as_array(); a && !for_scene) {
      std::string out;
      for (const auto& e : *a) {
        if (e.is_array() || e.is_table()) fail(where, "arrays must hold numbers or strings");
        out += (out.empty() ? "" : ",") + value_text(e, where, false);
      }
      return out;
    }
    fail(where, "expected a number, string or boolean");
  }

  const toml::table& table(const toml::node& n, const std::string& where) const {
    const toml::table* t = n.as_table();
    if (!t) fail(where, "expected a table");
    return *t;
  }

  // A table of subcommand options, checked against the known keys.
  Options options(const toml::node& n, const std::string& where, const std::set<std::string>& known,
                  const std::string& command) const {
    Options out;
    for (const auto& [k, v] : table(n, where)) {
      const std::string key = normalise_key(std::string(k.str()));
      const std::string at = where + "." + std::string(k.str());
      if (!known.count(key)) {
        std::string list;
        for (const auto& x : known) list += (list.empty() ? "" : ", ") + x;
        fail(at, "unknown " + command + " option (known: " + list + ")");
      }
      if (kFlagKeys.count(key) && !v.is_boolean()) fail(at, "expected true or false");
      out.emplace_back(key, value_text(v, at, false));
    }
    return out;
  }

  // [resources]: cpus = N, time = "...", over `into` (the defaults').
  Resources resources(const toml::node& n, const std::string& where, Resources into) const {
    for (const auto& [k, v] : table(n, where)) {
      const std::string key(k.str());
      const std::string at = where + "." + key;
      if (key == "cpus") {
        const auto* i = v.as_integer();
        if (!i || i->get() < 1 || i->get() > kMaxCpus)
          fail(at, "expected a whole number of cpus in 1.." + std::to_string(kMaxCpus));
        into.cpus = static_cast<int>(i->get());
      } else if (key == "time") {
        const auto* t = v.as_string();
        const bool ok = t && !t->get().empty() && std::all_of(t->get().begin(), t->get().end(), [](char c) {
          return (c >= '0' && c <= '9') || c == ':' || c == '-';
        });
        if (!ok) fail(at, "expected a time limit as sbatch --time takes it (\"90\", \"2:00:00\", \"1-12:00:00\")");
        into.time = t->get();
      } else {
        fail(at, "unknown key (cpus, time)");
      }
    }
    return into;
  }

  // [executor.slurm]: partition, account, sbatch = [...].
  SlurmSettings slurm(const toml::node& n, const std::string& where) const {
    SlurmSettings s;
    for (const auto& [k, v] : table(n, where)) {
      const std::string key(k.str());
      const std::string at = where + "." + key;
      if (key == "partition" || key == "account") {
        if (!v.is_string() || v.as_string()->get().empty()) fail(at, "expected a non-empty string");
        (key == "partition" ? s.partition : s.account) = v.as_string()->get();
      } else if (key == "sbatch" || key == "srun") {
        const toml::array* a = v.as_array();
        if (!a) fail(at, "expected an array of " + key + " arguments (strings)");
        for (const auto& e : *a) {
          if (!e.is_string() || e.as_string()->get().rfind("--", 0) != 0)
            fail(at, "expected " + key + " options as strings starting with -- (\"" +
                         (key == "sbatch" ? "--qos=long" : "--mpi=pmix") + "\")");
          (key == "sbatch" ? s.sbatch : s.srun).push_back(e.as_string()->get());
        }
      } else {
        fail(at, "unknown key (partition, account, sbatch, srun)");
      }
    }
    return s;
  }

  // engine = "minimal_dem" | "liggghts".
  Engine engine(const toml::node& v, const std::string& where) const {
    if (!v.is_string()) fail(where, "expected \"minimal_dem\" or \"liggghts\"");
    try {
      return engine_from_string(v.as_string()->get());
    } catch (const UsageError& e) {
      fail(where, e.what());
    }
  }

  // ranks = N: an integer in [1, kMaxRanks].
  int ranks(const toml::node& v, const std::string& where) const {
    const auto* i = v.as_integer();
    if (!i || i->get() < 1 || i->get() > kMaxRanks)
      fail(where, "expected a whole number of MPI ranks in 1.." + std::to_string(kMaxRanks));
    return static_cast<int>(i->get());
  }

  // replicas = N: an integer in [1, kMaxReplicas].
  int replicas(const toml::node& v, const std::string& where) const {
    const auto* i = v.as_integer();
    if (!i) fail(where, "expected a whole number of realisations");
    if (i->get() < 1 || i->get() > kMaxReplicas)
      fail(where, std::to_string(i->get()) + " is outside 1.." + std::to_string(kMaxReplicas) +
                      " (each replica is a full simulation)");
    return static_cast<int>(i->get());
  }

  // Scene keys: each is tried on a scene of the preset, so that an unknown key or a bad value
  // is reported here, with the manifest's name, rather than when the case runs.
  Options scene_options(const toml::node& n, const std::string& where, const std::string& preset) const {
    Options out;
    scene::Scene probe = scene::preset(scene::kind_from_string(preset.empty() ? "cs" : preset));
    for (const auto& [k, v] : table(n, where)) {
      const std::string at = where + "." + std::string(k.str());
      const std::string text = value_text(v, at, true);
      try {
        scene::set(probe, std::string(k.str()), text);
      } catch (const Error& e) {
        fail(at, e.what());
      }
      out.emplace_back(std::string(k.str()), text);
    }
    return out;
  }

 private:
  fs::path path_;
};

void merge(Options& into, const Options& later) {
  for (const auto& kv : later) {
    into.erase(std::remove_if(into.begin(), into.end(), [&](const auto& e) { return e.first == kv.first; }), into.end());
    into.push_back(kv);
  }
}

bool valid_name(const std::string& s) {
  if (s.empty() || s[0] == '.') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
  });
}

}  // namespace

fs::path data_directory() { return rodflow::data_directory(); }  // common/data_dir.h: RODFLOW_DATA, then <exe>/../share/rodflow

fs::path find_manifest(const std::string& campaign, const fs::path& data_dir) {
  fs::path p;
  if (campaign.size() > 5 && campaign.compare(campaign.size() - 5, 5, ".toml") == 0) p = campaign;
  else if (campaign.find('/') != std::string::npos) p = campaign;
  else p = data_dir / "campaigns" / (campaign + ".toml");
  std::error_code ec;  // a name the system refuses (too long) is a missing manifest, not an exception
  if (!fs::is_regular_file(p, ec))
    throw UsageError("--campaign " + campaign + ": no manifest " + p.string() +
                     " (give quick, paper, or a FILE.toml; RODFLOW_DATA sets the datasets directory)");
  return p;
}

Manifest read_manifest(const fs::path& path, const fs::path& data_dir) {
  Manifest m;
  m.path = path;
  // One read: the bytes hashed are the bytes parsed.
  const std::string text = read_input_file(path);
  m.sha256 = sha256_hex(text);
  toml::table t;
  try {
    t = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw DataError(path.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const Reader r(path);
  Options default_scene, default_analysis;
  const toml::node* default_scene_node = nullptr;
  int default_replicas = 1;
  Engine default_engine = Engine::kMinimalDem;
  int default_ranks = 1;
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (key == "campaign") {
      if (!v.is_string()) r.fail(key, "expected a string");
      m.name = v.as_string()->get();
    } else if (key == "title") {
      if (!v.is_string()) r.fail(key, "expected a string");
      m.title = v.as_string()->get();
    } else if (key == "defaults") {
      for (const auto& [dk, dv] : r.table(v, key)) {
        const std::string d(dk.str());
        if (d == "scene") default_scene_node = &dv;  // checked per preset below
        else if (d == "analysis") default_analysis = r.options(dv, "defaults.analysis", kAnalysisKeys, "rodflow analyze");
        else if (d == "fit") m.fit = r.options(dv, "defaults.fit", kFitKeys, "rodflow fit");
        else if (d == "replicas") default_replicas = r.replicas(dv, "defaults.replicas");
        else if (d == "resources") m.resources = r.resources(dv, "defaults.resources", {});
        else if (d == "engine") default_engine = r.engine(dv, "defaults.engine");
        else if (d == "ranks") default_ranks = r.ranks(dv, "defaults.ranks");
        else r.fail("defaults." + d, "unknown key (scene, analysis, fit, replicas, engine, ranks, resources)");
      }
    } else if (key == "case") {
      // read below, after the defaults
    } else if (key == "executor") {
      for (const auto& [ek, ev] : r.table(v, key)) {
        if (ek.str() != "slurm") r.fail("executor." + std::string(ek.str()), "unknown executor table (slurm)");
        m.slurm = r.slurm(ev, "executor.slurm");
      }
    } else {
      r.fail(key, "unknown key (campaign, title, defaults, case, executor)");
    }
  }
  if (m.name.empty()) r.fail("campaign", "missing (the campaign's name)");
  if (!valid_name(m.name)) r.fail("campaign", "'" + m.name + "' is not a file name ([A-Za-z0-9_.-])");
  if (m.title.empty()) m.title = "rodflow campaign " + m.name;
  if (default_scene_node) default_scene = r.scene_options(*default_scene_node, "defaults.scene", "cs");

  const toml::node* cases = t.get("case");
  if (!cases) r.fail("case", "no [[case]] entries");
  const toml::array* a = cases->as_array();
  if (!a || !a->is_array_of_tables()) r.fail("case", "expected [[case]] tables");
  std::set<std::string> case_names, names;  // names: of the realisations (work file stems)
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table& ct = *a->get(i)->as_table();
    std::string where = "case[" + std::to_string(i + 1) + "]";
    Case c;
    c.analysis = default_analysis;
    c.resources = m.resources;
    const toml::node *scene_node = nullptr, *import_node = nullptr, *analysis_node = nullptr,
                     *resources_node = nullptr;
    bool has_preset = false, has_dumps = false;
    std::optional<int> replicas, ranks;
    std::optional<Engine> engine;
    for (const auto& [k, v] : ct) {
      const std::string key(k.str());
      const std::string at = where + "." + key;
      if (key == "name") {
        if (!v.is_string()) r.fail(at, "expected a string");
        c.name = v.as_string()->get();
      } else if (key == "preset") {
        if (!v.is_string()) r.fail(at, "expected a string");
        c.preset = v.as_string()->get();
        if (c.preset != "cs" && c.preset != "ss" && c.preset != "ssh")
          r.fail(at, "'" + c.preset + "' is not cs, ss or ssh");
        has_preset = true;
      } else if (key == "dumps") {
        const toml::array* d = v.as_array();
        if (!d || d->empty()) r.fail(at, "expected a non-empty array of dump file names");
        for (const auto& f : *d) {
          if (!f.is_string()) r.fail(at, "expected file names (strings)");
          const fs::path rel = f.as_string()->get();
          fs::path found = rel.is_absolute() ? rel : path.parent_path() / rel;
          std::error_code ec;  // a name the system refuses (too long, say) is a missing file
          if (!fs::is_regular_file(found, ec) && !rel.is_absolute()) found = data_dir / rel;
          if (!fs::is_regular_file(found, ec))
            r.fail(at, "no dump file " + rel.string() + " (looked in " + path.parent_path().string() + " and " +
                           data_dir.string() + ")");
          c.dumps.push_back(found);
        }
        has_dumps = true;
      } else if (key == "fit") {
        if (!v.is_boolean()) r.fail(at, "expected true or false");
        c.in_fit = v.as_boolean()->get();
      } else if (key == "replicas") {
        replicas = r.replicas(v, at);
      } else if (key == "engine") {
        engine = r.engine(v, at);
      } else if (key == "ranks") {
        ranks = r.ranks(v, at);
      } else if (key == "scene") {
        scene_node = &v;
      } else if (key == "import") {
        import_node = &v;
      } else if (key == "analysis") {
        analysis_node = &v;
      } else if (key == "resources") {
        resources_node = &v;
      } else {
        r.fail(at, "unknown key (name, preset, scene, dumps, import, analysis, fit, replicas, engine, ranks, "
                   "resources)");
      }
    }
    if (c.name.empty()) r.fail(where, "missing name");
    where = "case '" + c.name + "'";
    if (!valid_name(c.name)) r.fail(where, "the name must be a file name ([A-Za-z0-9_.-])");
    if (!case_names.insert(c.name).second) r.fail(where, "two cases have this name");
    if (has_preset == has_dumps) r.fail(where, "give either preset (a minimal_dem scene) or dumps (a shipped dump)");
    c.simulated = has_preset;
    if (!c.simulated && replicas && *replicas > 1)
      r.fail(where + ".replicas", "a shipped dump is one realisation: replicas must be 1 (replicas are simulated)");
    c.replicas = c.simulated ? replicas.value_or(default_replicas) : 1;
    if (!c.simulated && (engine || ranks))
      r.fail(where + (engine ? ".engine" : ".ranks"), "only for simulated cases (preset): a shipped dump has been run");
    c.engine = engine.value_or(default_engine);
    if (ranks && c.engine != Engine::kLiggghts)
      r.fail(where + ".ranks", "MPI ranks are for engine = \"liggghts\" cases (minimal_dem takes resources.cpus threads)");
    c.ranks = c.simulated && c.engine == Engine::kLiggghts ? ranks.value_or(default_ranks) : 1;
    if (c.simulated && c.engine == Engine::kLiggghts && resources_node && resources_node->as_table() &&
        resources_node->as_table()->contains("cpus"))
      r.fail(where + ".resources.cpus", "a LIGGGHTS case's cores are its ranks (one cpu per rank): set ranks");
    // Realisation names (realisation_name) share one namespace with the case names.
    for (int k = 1; k <= c.replicas; ++k)
      if (!names.insert(realisation_name(c, k)).second)
        r.fail(where, "the name " + realisation_name(c, k) +
                          " is used twice (case names and the realisation names <case>.r<k> share the work directory)");
    if (c.simulated) {
      if (import_node) r.fail(where + ".import", "only for dump cases");
      if (default_scene_node) c.scene = r.scene_options(*default_scene_node, "defaults.scene", c.preset);
      if (scene_node) merge(c.scene, r.scene_options(*scene_node, where + ".scene", c.preset));
    } else {
      if (scene_node) r.fail(where + ".scene", "only for minimal_dem cases (preset)");
      if (import_node) c.import = r.options(*import_node, where + ".import", kImportKeys, "rodflow import liggghts");
    }
    if (resources_node) c.resources = r.resources(*resources_node, where + ".resources", c.resources);
    if (analysis_node) merge(c.analysis, r.options(*analysis_node, where + ".analysis", kAnalysisKeys, "rodflow analyze"));
    m.cases.push_back(std::move(c));
  }
  if (std::none_of(m.cases.begin(), m.cases.end(), [](const Case& c) { return c.in_fit; }))
    r.fail("case", "every case has fit = false: nothing to fit");
  return m;
}

std::string to_string(Engine engine) {
  switch (engine) {
    case Engine::kMinimalDem: return "minimal_dem";
    case Engine::kLiggghts: return "liggghts";
  }
  return "minimal_dem";
}

Engine engine_from_string(const std::string& text) {
  if (text == "minimal_dem") return Engine::kMinimalDem;
  if (text == "liggghts") return Engine::kLiggghts;
  throw UsageError("engine '" + text + "': expected minimal_dem or liggghts");
}

std::string realisation_name(const Case& c, int replica) {
  return c.replicas == 1 ? c.name : c.name + ".r" + std::to_string(replica);
}

std::vector<std::string> to_arguments(const Options& options) {
  std::vector<std::string> out;
  for (const auto& [k, v] : options) {
    std::string flag = "--" + k;
    std::replace(flag.begin(), flag.end(), '_', '-');
    if (kFlagKeys.count(k)) {
      if (v == "true") out.push_back(flag);
      continue;
    }
    out.push_back(flag);
    out.push_back(v);
  }
  return out;
}

std::string option_value(const Options& options, const std::string& key) {
  std::string v;
  for (const auto& [k, val] : options)
    if (k == key) v = val;
  return v;
}

}  // namespace rodflow::campaign
