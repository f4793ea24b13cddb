// `rodflow reproduce --executor slurm` (docs/campaign.md#slurm): Slurm is the scheduler; this
// writes job scripts and calls sbatch, squeue, sacct and scancel, nothing more.
//   - one batch job per realisation: <work>/<name>.job.sh, which runs the realisation's commands
//     (realisation_commands.h: exactly what the local executor runs, on the same files), the
//     simulation with --threads = its cpus and --checkpoint <name>.checkpoint.h5 --resume, so
//     that a job killed (scancel, time limit, preemption) and submitted again continues from its
//     checkpoint; a LIGGGHTS case asks --ntasks = its ranks (one cpu each) and runs LIGGGHTS with
//     `srun -n ranks` ([executor.slurm] srun: its further options), again from the start when
//     submitted again; its job id in <name>.job.id, its output appended to <name>.job.log;
//   - then a fit and report job (report.job.sh), --dependency=afterok on the realisations'
//     jobs, which runs `rodflow reproduce --report-only` (every trajectory and analysis reused);
//   - resources from the manifest ([defaults.resources], [case.resources]: cpus, time),
//     placement from [executor.slurm] (partition, account, sbatch = [...], srun = [...]) and the
//     command line.
// A realisation's state (campaign_state) comes from squeue (pending, running) and the work
// directory (done: its analysis is there and its trajectory complete; failed: a job was
// submitted and neither holds, with sacct's state where accounting answers and the log's last
// line). A rerun submits the realisations that are neither done nor pending/running.
#pragma once
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rodflow/campaign/realisation_commands.h"
#include "rodflow/campaign/runner.h"

namespace rodflow::campaign {

enum class JobState { kNotSubmitted, kPending, kRunning, kDone, kFailed };
std::string to_string(JobState state);  // not submitted | pending | running | done | failed

struct JobStatus {
  JobState state = JobState::kNotSubmitted;
  std::string job_id;  // the last job submitted for it (empty: none)
  std::string detail;  // running: the log's last line (its progress); failed: why, and the log's last line
};

struct CampaignState {
  std::vector<JobStatus> realisations;  // as plan.realisations
  JobStatus report;                     // the fit and report job (done: <work>/report.json is there)
  bool scheduler = false;               // squeue answered
  std::size_t count(JobState state) const;
};

// The files of a job: <work>/<stem>.job.sh, .job.id, .job.log (stem: a realisation's name or "report").
std::filesystem::path job_file(const std::filesystem::path& work, const std::string& stem, const std::string& suffix);

// A job script. `commands`: the rodflow subcommands it runs, in order, each with its stdout file.
struct JobScript {
  std::string name;       // --job-name
  std::filesystem::path log;
  int tasks = 1;  // --ntasks (a LIGGGHTS case: its ranks)
  int cpus = 1;   // --cpus-per-task
  std::optional<std::string> time;
  SlurmSettings settings;
  std::filesystem::path directory;  // cd here first (the submitting directory: relative paths hold)
  std::filesystem::path rodflow;    // the binary
  std::vector<SelfCommand> commands;
};
std::string format_job_script(const JobScript& script);

// The realisation's job script (simulate only when its trajectory is not complete and reusable,
// or with resimulate).
JobScript realisation_job(const CampaignPlan& plan, const CasePlan& realisation, const RunnerOptions& options,
                          bool simulate);
// The fit and report job's script: `rodflow reproduce --report-only` of the same campaign.
JobScript report_job(const CampaignPlan& plan, const RunnerOptions& options);

// Reads the work directory, squeue and sacct.
CampaignState campaign_state(const CampaignPlan& plan);
void print_state(const CampaignPlan& plan, const CampaignState& state, std::ostream& os);
nlohmann::ordered_json to_json(const CampaignPlan& plan, const CampaignState& state);

struct Submission {
  std::vector<std::string> submitted;  // realisation names submitted now
  std::vector<std::string> job_ids;    // their job ids
  std::size_t active = 0, done = 0;    // left as they were
  std::string report_job;              // the fit and report job's id (empty: none submitted)
  std::string cancelled_report_job;    // a pending report job replaced by the new one
};
// Submits what is missing or failed, then the report job depending on every active job. Throws
// DataError when sbatch fails or a work path holds a file that is not this campaign's.
Submission submit_campaign(const CampaignPlan& plan, const RunnerOptions& options);
void print_submission(const CampaignPlan& plan, const Submission& s, std::ostream& os);
nlohmann::ordered_json to_json(const CampaignPlan& plan, const Submission& s);

}  // namespace rodflow::campaign
