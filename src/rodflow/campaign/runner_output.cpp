// What `rodflow reproduce` prints: the dry run and the campaign summary, as text or JSON
// (runner.h).
#include <cstdio>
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
  os << format("campaign %s (%s): %zu cases, %zu realisations, manifest %s (sha256 %.12s)\n", m.name.c_str(),
               m.title.c_str(), m.cases.size(), plan.realisations.size(), plan.manifest_path.c_str(), m.sha256.c_str());
  for (std::size_t i = 0; i < plan.realisations.size(); ++i) {
    const CasePlan& p = plan.realisations[i];
    const Case& c = *p.spec;
    const std::string& state = dry.cases[i].action;
    if (c.simulated)
      os << format("  %2zu %-22s %-4s R = %-4g seed = %-4lld N_p = %-5lld steps = %-9lld %.3g sphere-steps  ~%s  %s%s\n",
                   i + 1, p.name.c_str(), c.preset.c_str(), p.aspect_ratio, static_cast<long long>(p.seed),
                   static_cast<long long>(p.bodies), static_cast<long long>(p.steps), p.cost,
                   hms(p.cost / o.rate).c_str(), state.c_str(), c.in_fit ? "" : " (not in the fit)");
    else
      os << format("  %2zu %-22s dump %zu file(s), %.3g MB  %s%s\n", i + 1, p.name.c_str(), c.dumps.size(),
                   p.dump_bytes / 1e6, state.c_str(), c.in_fit ? "" : " (not in the fit)");
  }
  os << format("total %.4g grain-sphere steps (%.4g to simulate): about %s at %.3g grain-sphere steps/s -> %s\n",
               plan.total_cost, dry.pending_cost, hms(dry.pending_cost / o.rate).c_str(), o.rate, plan.output.c_str());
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
      e["seed"] = p.seed;
      e["aspect_ratio"] = p.aspect_ratio;
      e["bodies"] = p.bodies;
      e["grain_spheres"] = p.bodies * p.spheres_per_body;
      e["steps"] = p.steps;
      e["frames"] = p.frames;
      e["grain_sphere_steps"] = p.cost;
      e["estimated_seconds"] = p.cost / o.rate;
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
  j["rate"] = o.rate;
  j["estimated_seconds"] = dry.pending_cost / o.rate;
  return j;
}

void print_summary(const CampaignPlan& plan, const CampaignSummary& s, std::ostream& os) {
  os << s.fit.value("summary", "") << "\n";
  const std::filesystem::path cases = plan.output / "cases.csv";
  print_aligned(parse_csv(read_input_file(cases), cases.string()), os);
  os << format("reproduce %s: %zu cases, %zu realisations (%zu simulated, %zu reused, %zu imported), %.4g "
               "grain-sphere steps simulated, %d figures (%d rendered), %.1f s -> %s\n",
               plan.manifest.name.c_str(), plan.manifest.cases.size(), plan.realisations.size(),
               s.count(Source::kSimulated), s.count(Source::kReused),
               s.count(Source::kImported), s.simulated_cost, s.report.value("figures", 0),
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
                  {"in_fit", p.spec->in_fit},
                  {"grain_sphere_steps", p.cost},
                  {"produce_seconds", r.produce_seconds},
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
