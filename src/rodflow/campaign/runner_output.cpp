// What `rodflow reproduce` prints: the dry run and the campaign summary, as text or JSON
// (runner.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>

#include "rodflow/campaign/runner.h"
#include "rodflow/common/input_file.h"

namespace rodflow::campaign {
namespace {

std::string format(const char* f, auto... v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, v...);
  return buf;
}

}  // namespace

void print_dry_run(const CampaignPlan& plan, const DryRun& dry, const RunnerOptions& o, std::ostream& os) {
  const Manifest& m = plan.manifest;
  const RateEstimate& rate = dry.rate;
  os << format("campaign %s (%s): %zu cases, %zu realisations, manifest %s (sha256 %.12s)\n", m.name.c_str(),
               m.title.c_str(), m.cases.size(), plan.realisations.size(), plan.manifest_path.c_str(), m.sha256.c_str());
  os << format("rate: %.3g grain-sphere steps/s per core (%.3g at %d thread(s); source %s: %s); a run on c cores "
               "is assumed c times as fast\n",
               rate.per_core(), rate.rate, rate.threads, to_string(rate.source).c_str(), rate.detail.c_str());
  if (dry.liggghts) {
    const RateEstimate& lr = dry.liggghts_rate;
    os << format("liggghts rate: %.3g grain-sphere steps/s per rank (%.3g at %d rank(s); source %s: %s); a run on n "
                 "ranks is assumed n times as fast\n",
                 lr.per_core(), lr.rate, lr.threads, to_string(lr.source).c_str(), lr.detail.c_str());
  }
  double slurm_longest = 0, slurm_core_hours = 0, local_seconds = 0;
  double engine_core_hours[2] = {0, 0};  // minimal_dem, liggghts
  std::size_t to_run = 0;
  for (std::size_t i = 0; i < plan.realisations.size(); ++i) {
    const CasePlan& p = plan.realisations[i];
    const Case& c = *p.spec;
    const DryRunCase& d = dry.cases[i];
    if (c.simulated) {
      const bool runs = d.action == "simulate";
      const std::string engine = p.liggghts() ? "liggghts/" + std::to_string(c.ranks) : to_string(c.engine);
      os << format("  %2zu %-22s %-4s %-11s R = %-4g seed = %-4lld N_p = %-5lld steps = %-9lld %.3g sphere-steps  "
                   "%.3g core-h  ~%s on %d core(s)  %s%s\n",
                   i + 1, p.name.c_str(), c.preset.c_str(), engine.c_str(), p.aspect_ratio,
                   static_cast<long long>(p.seed), static_cast<long long>(p.bodies), static_cast<long long>(p.steps),
                   p.cost, d.core_hours, hms(estimated_seconds(dry.rate_of(p), p.cost, d.cpus)).c_str(), d.cpus,
                   d.action.c_str(), c.in_fit ? "" : " (not in the fit)");
      if (runs) {
        ++to_run;
        slurm_core_hours += d.core_hours;
        engine_core_hours[p.liggghts() ? 1 : 0] += d.core_hours;
        local_seconds += d.core_hours * 3600.0 / dry.cores;  // every core of this machine busy
        const int job_cores = p.liggghts() ? c.ranks : c.resources.cpus.value_or(1);
        slurm_longest = std::max(slurm_longest, estimated_seconds(dry.rate_of(p), p.cost, job_cores));
      }
    } else {
      os << format("  %2zu %-22s dump %zu file(s), %.3g MB  %s%s\n", i + 1, p.name.c_str(), c.dumps.size(),
                   p.dump_bytes / 1e6, d.action.c_str(), c.in_fit ? "" : " (not in the fit)");
    }
  }
  os << format("total %.4g grain-sphere steps (%.4g to simulate in %zu realisation(s)): %.4g core-hours\n",
               plan.total_cost, dry.pending_cost, to_run, slurm_core_hours);
  os << format("  executor local (--jobs %d, %d core(s)): about %s wall\n", o.jobs, dry.cores, hms(local_seconds).c_str());
  os << format("  executor slurm (cpus per case from [resources], default 1; LIGGGHTS: one per rank): %zu job(s), %.4g "
               "core-hours, the longest %s, then the fit and report job\n",
               to_run, slurm_core_hours, hms(slurm_longest).c_str());
  os << format("  engine minimal_dem: %.4g grain-sphere steps, %.4g core-hours\n",
               dry.pending_cost - dry.pending_liggghts_cost, engine_core_hours[0]);
  if (dry.liggghts)
    os << format("  engine liggghts: %.4g grain-sphere steps, %.4g core-hours\n", dry.pending_liggghts_cost,
                 engine_core_hours[1]);
  os << format("report -> %s\n", plan.output.c_str());
}

nlohmann::ordered_json to_json(const CampaignPlan& plan, const DryRun& dry, const RunnerOptions& o) {
  nlohmann::ordered_json jc = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < plan.realisations.size(); ++i) {
    const CasePlan& p = plan.realisations[i];
    const Case& c = *p.spec;
    nlohmann::ordered_json e;
    e["name"] = p.name;
    e["group"] = p.group;
    e["replica"] = p.replica;
    e["kind"] = c.simulated ? c.preset : "dump";
    e["in_fit"] = c.in_fit;
    e["action"] = dry.cases[i].action;
    if (c.simulated) {
      e["engine"] = to_string(c.engine);
      if (p.liggghts()) e["ranks"] = c.ranks;
      e["seed"] = p.seed;
      e["aspect_ratio"] = p.aspect_ratio;
      e["bodies"] = p.bodies;
      e["grain_spheres"] = p.bodies * p.spheres_per_body;
      e["steps"] = p.steps;
      e["frames"] = p.frames;
      e["grain_sphere_steps"] = p.cost;
      e["cpus"] = dry.cases[i].cpus;
      e["core_hours"] = dry.cases[i].core_hours;
      e["estimated_seconds"] = estimated_seconds(dry.rate_of(p), p.cost, dry.cases[i].cpus);
    } else {
      e["dump_bytes"] = p.dump_bytes;
    }
    jc.push_back(e);
  }
  nlohmann::ordered_json j;
  j["campaign"] = plan.manifest.name;
  j["manifest"] = {{"path", plan.manifest_path.string()}, {"sha256", plan.manifest.sha256}};
  j["case_count"] = plan.manifest.cases.size();
  j["cases"] = jc;  // one entry per realisation
  j["grain_sphere_steps"] = plan.total_cost;
  j["pending_grain_sphere_steps"] = dry.pending_cost;
  j["rate"] = {{"source", to_string(dry.rate.source)},
               {"detail", dry.rate.detail},
               {"grain_sphere_steps_per_second", dry.rate.rate},
               {"threads", dry.rate.threads},
               {"per_core", dry.rate.per_core()}};
  if (dry.liggghts)
    j["liggghts_rate"] = {{"source", to_string(dry.liggghts_rate.source)},
                          {"detail", dry.liggghts_rate.detail},
                          {"grain_sphere_steps_per_second", dry.liggghts_rate.rate},
                          {"ranks", dry.liggghts_rate.threads},
                          {"per_rank", dry.liggghts_rate.per_core()}};
  j["executor"] = to_string(o.executor);
  double hours = 0;
  for (std::size_t i = 0; i < plan.realisations.size(); ++i)
    if (dry.cases[i].action == "simulate") hours += dry.cases[i].core_hours;
  j["core_hours"] = hours;
  j["estimated_seconds"] = hours * 3600.0 / dry.cores;  // local, every core
  return j;
}

// The case table for a terminal: numbers to 4 significant digits, columns empty in every row left out.
CsvTable compact(CsvTable t) {
  std::vector<bool> keep(t.header.size(), false);
  for (auto& row : t.rows)
    for (std::size_t i = 0; i < row.size(); ++i) {
      keep[i] = keep[i] || !row[i].empty();
      char* end = nullptr;
      const double v = std::strtod(row[i].c_str(), &end);
      if (!row[i].empty() && end && *end == '\0' && std::isfinite(v)) row[i] = format("%.4g", v);
    }
  CsvTable out;
  for (std::size_t i = 0; i < t.header.size(); ++i)
    if (keep[i]) out.header.push_back(t.header[i]);
  for (const auto& row : t.rows) {
    std::vector<std::string> cells;
    for (std::size_t i = 0; i < row.size(); ++i)
      if (keep[i]) cells.push_back(row[i]);
    out.rows.push_back(std::move(cells));
  }
  return out;
}

void print_summary(const CampaignPlan& plan, const CampaignSummary& s, std::ostream& os) {
  os << s.fit.value("summary", "") << "\n";
  const std::filesystem::path cases = plan.output / "cases.csv";
  print_aligned(compact(parse_csv(read_input_file(cases), cases.string())), os);
  // What each realisation cost, from the campaign table: its engine, cores, wall and core-seconds.
  const std::filesystem::path costs = plan.output / "campaign.csv";
  const CsvTable all = parse_csv(read_input_file(costs), costs.string());
  CsvTable cost;
  const std::vector<std::string> columns = {"case",           "engine",       "source",         "cores",
                                            "steps",          "grain_sphere_steps", "produce_seconds",
                                            "core_seconds",   "import_seconds"};
  std::vector<std::size_t> at;
  for (const auto& name : columns)
    at.push_back(static_cast<std::size_t>(std::find(all.header.begin(), all.header.end(), name) - all.header.begin()));
  cost.header = columns;
  for (const auto& row : all.rows) {
    std::vector<std::string> r;
    for (std::size_t k : at) r.push_back(k < row.size() ? row[k] : "");
    cost.rows.push_back(r);
  }
  print_aligned(cost, os);
  os << format("reproduce %s: %zu cases, %zu realisations (%zu simulated, %zu reused, %zu imported), %.4g "
               "grain-sphere steps simulated%s, %d figures (%d rendered), %.1f s -> %s\n",
               plan.manifest.name.c_str(), plan.manifest.cases.size(), plan.realisations.size(),
               s.count(Source::kSimulated), s.count(Source::kReused),
               s.count(Source::kImported), s.simulated_cost, s.report_only ? " before this run (report only)" : "",
               s.report.value("figures", 0),
               s.report.value("figures_rendered", 0), s.wall_seconds, plan.output.c_str());
}

nlohmann::ordered_json to_json(const CampaignPlan& plan, const CampaignSummary& s) {
  nlohmann::ordered_json j;
  j["campaign"] = plan.manifest.name;
  j["output"] = plan.output.string();
  j["work"] = plan.work.string();
  j["manifest"] = {{"path", plan.manifest_path.string()}, {"sha256", plan.manifest.sha256}};
  j["fit_line"] = s.fit.value("summary", "");
  j["b"] = s.fit.value("b", 0.0);
  j["b_ci95"] = s.fit["b_ci95"];
  j["simulated"] = s.count(Source::kSimulated);
  j["reused"] = s.count(Source::kReused);
  j["imported"] = s.count(Source::kImported);
  j["case_count"] = plan.manifest.cases.size();
  nlohmann::ordered_json jc = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < plan.realisations.size(); ++i) {
    const CaseRun& r = s.runs[i];
    const CasePlan& p = plan.realisations[i];
    jc.push_back({{"name", p.name},
                  {"group", p.group},
                  {"replica", p.replica},
                  {"seed", p.spec->simulated ? nlohmann::ordered_json(p.seed) : nlohmann::ordered_json(nullptr)},
                  {"source", to_string(r.source)},
                  {"engine", p.spec->simulated ? nlohmann::ordered_json(to_string(p.engine())) : nlohmann::ordered_json(nullptr)},
                  {"in_fit", p.spec->in_fit},
                  {"grain_sphere_steps", p.cost},
                  {"cores", r.cores},
                  {"produce_seconds", r.produce_seconds},
                  {"core_seconds", r.core_seconds},
                  {"import_seconds", r.import_seconds},
                  {"analyze_seconds", r.analyze_seconds},
                  {"S", r.analysis.value("S", nlohmann::json())},
                  {"k", r.analysis.value("k", nlohmann::json())},
                  {"kinematic_slices", r.analysis.value("kinematic_slices", 0)},
                  {"orientation_slices", r.analysis.value("orientation_slices", 0)}});
  }
  j["cases"] = jc;  // one entry per realisation
  j["figures"] = s.report.value("figures", 0);
  j["figures_rendered"] = s.report.value("figures_rendered", 0);
  j["wall_seconds"] = s.wall_seconds;
  return j;
}

}  // namespace rodflow::campaign
