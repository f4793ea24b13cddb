// The Campaign section of a campaign's report and campaign.csv (campaign_report.h).
#include "rodflow/campaign/campaign_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rodflow::campaign {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The cells of one realisation shared by the Markdown table and the CSV ("" where they do not apply).
struct CaseCells {
  std::string seed, kind, engine, R, bodies, steps, cost, cores, core_seconds, import_seconds, rate;
};
CaseCells cells(const CasePlan& p, const CaseRun& r) {
  const Case& c = *p.spec;
  const bool now = r.source == Source::kSimulated;
  return {c.simulated ? std::to_string(p.seed) : "",
          c.simulated ? c.preset : "dump",
          c.simulated ? to_string(c.engine) : "",
          c.simulated ? fmt("%g", p.aspect_ratio) : "",
          c.simulated ? std::to_string(p.bodies) : "",
          c.simulated ? std::to_string(p.steps) : "",
          c.simulated ? fmt("%.4g", p.cost) : "",
          c.simulated && r.cores > 0 ? std::to_string(r.cores) : "",
          now ? fmt("%.1f", r.core_seconds) : (c.simulated ? "0" : ""),
          r.import_seconds > 0 || p.liggghts() || !c.simulated ? fmt("%.1f", r.import_seconds) : "",
          r.rate > 0 ? fmt("%.3g", r.rate) : ""};
}

}  // namespace

std::string to_string(Source s) {
  switch (s) {
    case Source::kSimulated: return "simulated";
    case Source::kReused: return "reused";
    case Source::kImported: return "imported";
  }
  return "imported";
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) s = 0;
  const long t = std::lround(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

double simulated_cost(const CampaignRecord& rec) {
  double cost = 0;
  for (std::size_t i = 0; i < rec.plans->size(); ++i)
    if ((*rec.runs)[i].source == Source::kSimulated) cost += (*rec.plans)[i].cost;
  return cost;
}

std::string campaign_section(const CampaignRecord& rec, const std::string& manifest_text) {
  const Manifest& m = *rec.manifest;
  const auto& plans = *rec.plans;
  const auto& runs = *rec.runs;
  std::ostringstream md;
  md << "\n## Campaign\n\n";
  md << "Written by `rodflow reproduce`: every case ran through the subcommands (`rodflow scene` library, `rodflow "
        "simulate`, `rodflow import liggghts`, `rodflow analyze`, `rodflow fit`, `rodflow report`) spawned from the "
        "same binary; their outputs are in the work directory.\n\n";
  md << "- campaign: `" << m.name << "` (" << m.title << ")\n";
  md << "- manifest: `" << rec.manifest_path.string() << "`, sha256 `" << m.sha256 << "`\n";
  md << "- work directory: `" << rec.work.string() << "`\n";
  md << "- command line: `" << rec.command_line << "`\n";
  if (rec.report_only)
    md << "- wall time: " << fmt("%.1f", rec.wall_seconds) << " s for the fit and report alone (`--report-only`: fit "
       << fmt("%.1f", rec.fit_seconds) << " s, report " << fmt("%.1f", rec.report_seconds)
       << " s); the realisations ran before it (earlier runs, or the batch jobs this one followed), their run seconds below\n";
  else
    md << "- wall time: " << fmt("%.1f", rec.wall_seconds) << " s in all (fit " << fmt("%.1f", rec.fit_seconds)
       << " s, report " << fmt("%.1f", rec.report_seconds) << " s)\n";
  md << "- realisations: " << plans.size() << " of " << m.cases.size() << " cases, " << rec.jobs << " at a time, "
     << (rec.threads ? std::to_string(*rec.threads) + " thread(s) each" : std::string("the scene's threads"))
     << "\n";
  double sum_cost = 0;
  for (const auto& p : plans) sum_cost += p.cost;
  md << "- cost: " << fmt("%.4g", sum_cost) << " grain-sphere steps in the campaign, " << fmt("%.4g", simulated_cost(rec))
     << (rec.report_only ? " simulated before this run (which only fitted and reported)\n\n" : " simulated at this run\n\n");
  md << "| realisation | case | replica | seed | kind | engine | in fit | trajectory | R | N_p | steps | grain-sphere "
        "steps | cores | run s | core-s | import s | analyze s | grain-sphere steps/s |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const CasePlan& p = plans[i];
    const Case& c = *p.spec;
    const CaseRun& r = runs[i];
    const CaseCells x = cells(plans[i], r);
    const std::string produce =
        r.source != Source::kReused
            ? fmt("%.1f", r.produce_seconds)
            : (r.earlier_seconds > 0 ? "0 (reused; simulated in " + fmt("%.1f", r.earlier_seconds) + ")" : "0 (reused)");
    md << "| " << p.name << " | " << p.group << " | " << p.replica << " | " << x.seed << " | " << x.kind << " | "
       << x.engine << " | " << (c.in_fit ? "yes" : "no") << " | " << to_string(r.source) << " | " << x.R << " | "
       << x.bodies << " | " << x.steps << " | " << x.cost << " | " << x.cores << " | " << produce << " | "
       << x.core_seconds << " | " << x.import_seconds << " | " << fmt("%.1f", r.analyze_seconds) << " | " << x.rate
       << " |\n";
  }
  md << "\nThe manifest as run:\n\n```toml\n" << manifest_text << "```\n";
  return md.str();
}

report::DataTable campaign_table(const CampaignRecord& rec) {
  using report::CsvColumn;
  report::DataTable t;
  t.caption = "Campaign: one row per realisation";
  const auto col = [](const char* name, bool text, const char* unit, const char* what) {
    return report::Column{name, {CsvColumn{name, text, text ? "" : unit, what}}};
  };
  t.columns = {col("case", true, "", "the realisation"),
               col("group", true, "", "the case it realises"),
               col("replica", false, "1", "replica number, 1-based"),
               col("seed", false, "1", "insertion seed (empty: an imported dump)"),
               col("kind", true, "", "scene preset (cs, ss, ssh) or dump"),
               col("engine", true, "", "the engine that ran it (minimal_dem, liggghts; empty: an imported dump)"),
               col("in_fit", false, "1", "1 when the realisation is in the collapse fit"),
               col("source", true, "", "simulated, reused or imported"),
               col("aspect_ratio", false, "1", "aspect ratio R (empty: an imported dump)"),
               col("bodies", false, "1", "clumps in the scene"),
               col("grain_spheres", false, "1", "grain spheres (bodies x spheres per body)"),
               col("steps", false, "1", "time steps of the run"),
               col("grain_sphere_steps", false, "1", "cost: steps x grain spheres"),
               col("cores", false, "1", "cores the run used (threads, or LIGGGHTS ranks)"),
               col("produce_seconds", false, "s", "wall seconds to simulate or import at this run"),
               col("core_seconds", false, "s", "cores x wall seconds of the run"),
               col("import_seconds", false, "s", "wall seconds importing a LIGGGHTS run's dumps"),
               col("analyze_seconds", false, "s", "wall seconds of the analysis"),
               col("grain_sphere_steps_per_second", false, "1/s", "measured speed"),
               col("earlier_simulate_seconds", false, "s", "a reused trajectory: wall seconds of the run that made it")};
  const auto c = [](const std::string& v) { return report::Cell{v, {v}}; };
  for (std::size_t i = 0; i < rec.plans->size(); ++i) {
    const CasePlan& p = (*rec.plans)[i];
    const CaseRun& r = (*rec.runs)[i];
    const CaseCells x = cells(p, r);
    const bool now = r.source == Source::kSimulated;
    t.rows.push_back({c(p.name), c(p.group), c(std::to_string(p.replica)), c(x.seed), c(x.kind), c(x.engine),
                      c(p.spec->in_fit ? "1" : "0"), c(to_string(r.source)), c(x.R), c(x.bodies),
                      c(p.spec->simulated ? std::to_string(p.bodies * p.spheres_per_body) : ""), c(x.steps), c(x.cost),
                      c(x.cores), c(fmt("%.3f", r.source == Source::kReused ? 0.0 : r.produce_seconds)),
                      c(now ? fmt("%.3f", r.core_seconds) : (p.spec->simulated ? "0.000" : "")),
                      c(x.import_seconds.empty() ? "" : fmt("%.3f", r.import_seconds)), c(fmt("%.3f", r.analyze_seconds)),
                      c(x.rate), c(r.earlier_seconds > 0 ? fmt("%.3f", r.earlier_seconds) : "")});
  }
  return t;
}

}  // namespace rodflow::campaign
