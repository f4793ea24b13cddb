// The Slurm executor's job scripts and their submission (slurm_executor.h).
#include <cstdio>
#include <ostream>
#include <sstream>

#include "rodflow/campaign/realisation_commands.h"
#include "rodflow/campaign/runner.h"
#include "rodflow/campaign/slurm_executor.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/child_process.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"

namespace rodflow::campaign {

namespace fs = std::filesystem;

namespace {

// 'text' for sh, with ' as '\''.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string interval_text(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", seconds);
  return buf;
}

// The manifest's [executor.slurm] with the command line's over it.
SlurmSettings settings_of(const CampaignPlan& plan, const RunnerOptions& o) {
  SlurmSettings s = plan.manifest.slurm;
  if (!o.slurm.partition.empty()) s.partition = o.slurm.partition;
  if (!o.slurm.account.empty()) s.account = o.slurm.account;
  append(s.sbatch, o.slurm.sbatch);
  append(s.srun, o.slurm.srun);
  return s;
}

// sbatch --parsable: "<id>" or "<id>;<cluster>".
std::string sbatch(const fs::path& script, const std::vector<std::string>& dependency, const std::string& what) {
  std::vector<std::string> argv{"sbatch", "--parsable"};
  if (!dependency.empty()) {
    std::string d = "--dependency=afterok";
    for (const auto& id : dependency) d += ":" + id;
    argv.push_back(d);
  }
  argv.push_back(script.string());
  const process::ChildResult r = process::run_checked(argv, what);
  std::string id = r.stdout_text.substr(0, r.stdout_text.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789_") != std::string::npos)
    throw DataError(what + ": sbatch printed '" + r.stdout_text + "', not a job id");
  return id;
}

std::string write_and_submit(const JobScript& job, const fs::path& script, const fs::path& id_file,
                             const std::vector<std::string>& dependency, const std::string& what) {
  write_text_atomically(script, format_job_script(job));
  fs::permissions(script, fs::perms::owner_exec, fs::perm_options::add);
  const std::string id = sbatch(script, dependency, what);
  write_text_atomically(id_file, id + "\n");
  return id;
}

}  // namespace

fs::path job_file(const fs::path& work, const std::string& stem, const std::string& suffix) {
  return work / (stem + ".job." + suffix);
}

std::string format_job_script(const JobScript& j) {
  std::ostringstream os;
  os << "#!/bin/sh\n";
  os << "#SBATCH --job-name=" << j.name << "\n";
  os << "#SBATCH --output=" << fs::absolute(j.log).string() << "\n";
  os << "#SBATCH --open-mode=append\n";
  os << "#SBATCH --ntasks=" << j.tasks << "\n";
  os << "#SBATCH --cpus-per-task=" << j.cpus << "\n";
  if (j.time) os << "#SBATCH --time=" << *j.time << "\n";
  if (!j.settings.partition.empty()) os << "#SBATCH --partition=" << j.settings.partition << "\n";
  if (!j.settings.account.empty()) os << "#SBATCH --account=" << j.settings.account << "\n";
  for (const auto& a : j.settings.sbatch) os << "#SBATCH " << a << "\n";
  os << "# Written by rodflow reproduce --executor slurm (docs/campaign.md); submitted again by a rerun.\n";
  os << "set -e\n";
  os << "echo \"rodflow: job $SLURM_JOB_ID of " << j.name << " on $(hostname) at $(date -u +%FT%TZ)\" >&2\n";
  os << "cd " << quoted(j.directory.string()) << "\n";
  for (const SelfCommand& c : j.commands) {
    os << quoted(j.rodflow.string());
    for (const auto& a : c.args) os << " " << quoted(a);
    os << " > " << quoted(c.stdout_file.string()) << "\n";
  }
  os << "echo \"rodflow: job $SLURM_JOB_ID of " << j.name << " done at $(date -u +%FT%TZ)\" >&2\n";
  return os.str();
}

JobScript realisation_job(const CampaignPlan& plan, const CasePlan& p, const RunnerOptions& o, bool simulate) {
  JobScript j;
  j.name = plan.manifest.name + "." + p.name;
  j.log = job_file(plan.work, p.name, "log");
  // A LIGGGHTS case: one task per rank, one cpu each (srun -n ranks); minimal_dem: one task of
  // `cpus` threads.
  j.tasks = p.liggghts() ? p.spec->ranks : 1;
  j.cpus = p.liggghts() ? 1 : p.spec->resources.cpus.value_or(1);
  j.time = p.spec->resources.time;
  j.settings = settings_of(plan, o);
  j.directory = fs::current_path();
  j.rodflow = process::self_executable();
  ProduceOptions produce;
  produce.progress = o.child_progress == ProgressMode::kQuiet
                         ? Args{"--quiet"}
                         : Args{"--progress-interval", interval_text(o.progress_interval)};
  produce.threads = j.cpus;
  produce.checkpoint = true;  // minimal_dem resumes; a LIGGGHTS run starts again
  produce.launcher = io::Launcher::kSrun;
  produce.launcher_args = j.settings.srun;
  if (!p.spec->simulated || simulate)
    for (const SelfCommand& c : produce_commands(p, produce)) j.commands.push_back(c);
  j.commands.push_back(analyze_command(p));
  return j;
}

JobScript report_job(const CampaignPlan& plan, const RunnerOptions& o) {
  JobScript j;
  j.name = plan.manifest.name + ".report";
  j.log = job_file(plan.work, "report", "log");
  j.cpus = plan.manifest.resources.cpus.value_or(1);
  j.time = plan.manifest.resources.time;
  j.settings = settings_of(plan, o);
  j.directory = fs::current_path();
  j.rodflow = process::self_executable();
  SelfCommand c{{"reproduce", "--campaign", plan.manifest_path.string(), "--work", plan.work.string(), "-o",
                 plan.output.string(), "--report-only", "--jobs", std::to_string(j.cpus), "--progress-interval",
                 interval_text(o.progress_interval)},
                job_file(plan.work, "report", "out")};
  j.commands.push_back(c);
  return j;
}

Submission submit_campaign(const CampaignPlan& plan, const RunnerOptions& o) {
  fs::create_directories(plan.work);
  const CampaignState state = campaign_state(plan);
  Submission s;
  std::vector<std::string> wait_for;  // job ids the report job depends on
  std::vector<bool> simulated(plan.realisations.size());
  for (std::size_t i = 0; i < simulated.size(); ++i) simulated[i] = plan.realisations[i].spec->simulated;
  // Costliest first: the scheduler starts equal-priority jobs in submission order.
  for (std::size_t i : costliest_first(plan.realisations, simulated)) {
    const CasePlan& p = plan.realisations[i];
    const JobStatus& st = state.realisations[i];
    if (st.state == JobState::kPending || st.state == JobState::kRunning) {
      ++s.active;
      wait_for.push_back(st.job_id);
      continue;
    }
    if (st.state == JobState::kDone && !o.resimulate) {
      ++s.done;
      continue;
    }
    bool simulate = false;
    if (p.spec->simulated) {
      const auto r = check_trajectory(p);
      if (r.state == Reuse::kForeign)
        throw DataError(p.trajectory.string() + ": " + r.reason +
                        "; it is not a work file of this campaign: move it away or choose another --work");
      simulate = o.resimulate || r.state != Reuse::kReusable;
      if (!fs::exists(p.scene_file) || read_input_file(p.scene_file) != p.scene_toml)
        write_text_atomically(p.scene_file, p.scene_toml);
    }
    const std::string what = plan.manifest.path.string() + ": case '" + p.name + "': sbatch";
    const std::string id = write_and_submit(realisation_job(plan, p, o, simulate), job_file(plan.work, p.name, "sh"),
                                            job_file(plan.work, p.name, "id"), {}, what);
    s.submitted.push_back(p.name);
    s.job_ids.push_back(id);
    wait_for.push_back(id);
    if (o.progress) o.progress("[reproduce] submitted " + p.name + " as job " + id + (simulate ? "" : " (analyze only)"));
  }
  const JobState report = state.report.state;
  const bool report_active = report == JobState::kPending || report == JobState::kRunning;
  if (report_active && s.submitted.empty()) return s;  // it waits for what is running
  if (report == JobState::kDone && s.submitted.empty() && s.active == 0) return s;  // nothing to do
  if (report == JobState::kPending) {  // it may wait on a failed job: replaced
    process::run({"scancel", state.report.job_id});
    s.cancelled_report_job = state.report.job_id;
  }
  s.report_job = write_and_submit(report_job(plan, o), job_file(plan.work, "report", "sh"),
                                  job_file(plan.work, "report", "id"), wait_for,
                                  plan.manifest.path.string() + ": the fit and report job: sbatch");
  return s;
}

void print_submission(const CampaignPlan& plan, const Submission& s, std::ostream& os) {
  os << "reproduce " << plan.manifest.name << " --executor slurm: " << s.submitted.size() << " job(s) submitted, "
     << s.active << " pending or running, " << s.done << " done";
  if (!s.report_job.empty()) os << "; fit and report job " << s.report_job << " after them -> " << plan.output.string();
  else os << "; no fit and report job submitted (one is waiting, or the report is up to date)";
  if (!s.cancelled_report_job.empty()) os << " (replaces job " << s.cancelled_report_job << ")";
  os << "\n`rodflow reproduce --campaign " << plan.manifest_path.string() << " --work " << plan.work.string()
     << " --status` shows their states\n";
}

nlohmann::ordered_json to_json(const CampaignPlan& plan, const Submission& s) {
  nlohmann::ordered_json j;
  j["campaign"] = plan.manifest.name;
  j["work"] = plan.work.string();
  j["executor"] = "slurm";
  nlohmann::ordered_json sub = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < s.submitted.size(); ++i) sub.push_back({{"name", s.submitted[i]}, {"job_id", s.job_ids[i]}});
  j["submitted"] = sub;
  j["active"] = s.active;
  j["done"] = s.done;
  j["report_job"] = s.report_job.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.report_job);
  return j;
}

}  // namespace rodflow::campaign
