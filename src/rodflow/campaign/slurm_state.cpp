// The state of a campaign's realisations and report job, from the work directory, squeue and
// sacct (slurm_executor.h).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>

#include "rodflow/campaign/realisation_commands.h"
#include "rodflow/campaign/slurm_executor.h"
#include "rodflow/common/child_process.h"
#include "rodflow/common/input_file.h"

namespace rodflow::campaign {

namespace fs = std::filesystem;

std::string to_string(JobState s) {
  switch (s) {
    case JobState::kNotSubmitted: return "not submitted";
    case JobState::kPending: return "pending";
    case JobState::kRunning: return "running";
    case JobState::kDone: return "done";
    case JobState::kFailed: return "failed";
  }
  return "not submitted";
}

std::size_t CampaignState::count(JobState s) const {
  return static_cast<std::size_t>(
      std::count_if(realisations.begin(), realisations.end(), [&](const JobStatus& j) { return j.state == s; }));
}

namespace {

// A scheduler command's result; its stderr ("accounting storage is disabled") is not the user's.
process::ChildResult ask(const std::vector<std::string>& argv) {
  process::ChildOptions o;
  o.stderr_file = "/dev/null";
  return process::run(argv, o);
}

// Job id -> Slurm state (PENDING, RUNNING, ...) of this user's jobs in the queue; `answered`
// false when squeue is not there or fails (no scheduler to ask).
std::map<std::string, std::string> queued_jobs(bool& answered) {
  std::map<std::string, std::string> jobs;
  answered = false;
  try {
    const process::ChildResult r = ask({"squeue", "--me", "-h", "-o", "%i %T"});
    if (!r.ok()) return jobs;
    answered = true;
    std::istringstream in(r.stdout_text);
    std::string id, state;
    while (in >> id >> state) jobs[id] = state;
  } catch (const std::exception&) {
  }
  return jobs;
}

// sacct's state of a finished job (CANCELLED by 0, TIMEOUT, FAILED, ...), "" when accounting
// does not answer; else scontrol's while the controller still remembers the job.
std::string finished_state(const std::string& id) {
  try {
    const process::ChildResult r = ask({"sacct", "-n", "-X", "-P", "-j", id, "-o", "State"});
    std::string s = r.stdout_text.substr(0, r.stdout_text.find('\n'));
    if (r.ok() && !s.empty()) return s;
    const process::ChildResult c = ask({"scontrol", "-o", "show", "job", id});
    const auto at = c.stdout_text.find("JobState=");
    if (c.ok() && at != std::string::npos) {
      s = c.stdout_text.substr(at + 9);
      s = s.substr(0, s.find(' '));
      const auto reason = c.stdout_text.find("Reason=");
      if (reason != std::string::npos) {
        const std::string why = c.stdout_text.substr(reason + 7, c.stdout_text.find(' ', reason) - reason - 7);
        if (why != "None") s += " (" + why + ")";
      }
      return s;
    }
  } catch (const std::exception&) {
  }
  return "";
}

// The last non-empty line of a file (its last 8 kB), "" when it cannot be read.
std::string last_line(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  std::replace(tail.begin(), tail.end(), '\r', '\n');  // a live display's redraws
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  return tail.substr(tail.rfind('\n') == std::string::npos ? 0 : tail.rfind('\n') + 1);
}

std::string job_id_of(const fs::path& work, const std::string& stem) {
  std::error_code ec;
  const fs::path f = job_file(work, stem, "id");
  if (!fs::is_regular_file(f, ec)) return "";
  std::string id = read_input_file(f);
  id.erase(std::remove_if(id.begin(), id.end(), [](char c) { return c == '\n' || c == ' '; }), id.end());
  return id;
}

bool parses_as_json(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;
  try {
    return nlohmann::json::parse(read_input_file(p)).is_object();
  } catch (const std::exception&) {
    return false;
  }
}

bool realisation_done(const CasePlan& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p.analysis, ec) || !parses_as_json(analyze_log(p))) return false;
  return p.spec->simulated ? check_trajectory(p).state == Reuse::kReusable : fs::is_regular_file(p.trajectory, ec);
}

JobStatus status_of(const std::string& id, const std::map<std::string, std::string>& queue, bool done,
                    const fs::path& log) {
  JobStatus s;
  s.job_id = id;
  const auto q = id.empty() ? queue.end() : queue.find(id);
  if (q != queue.end()) {
    const std::string& st = q->second;
    s.state = st == "PENDING" || st == "CONFIGURING" || st == "REQUEUED" ? JobState::kPending : JobState::kRunning;
    if (s.state == JobState::kRunning) s.detail = last_line(log);
    if (st != "PENDING" && st != "RUNNING") s.detail = st + (s.detail.empty() ? "" : ": " + s.detail);
    return s;
  }
  if (done) {
    s.state = JobState::kDone;
    return s;
  }
  if (id.empty()) return s;
  s.state = JobState::kFailed;
  const std::string slurm = finished_state(id);
  const std::string line = last_line(log);
  s.detail = (slurm.empty() ? "" : slurm + ": ") + (line.empty() ? "no log " + log.string() : line);
  return s;
}

}  // namespace

CampaignState campaign_state(const CampaignPlan& plan) {
  CampaignState state;
  const auto queue = queued_jobs(state.scheduler);
  for (const CasePlan& p : plan.realisations)
    state.realisations.push_back(
        status_of(job_id_of(plan.work, p.name), queue, realisation_done(p), job_file(plan.work, p.name, "log")));
  state.report = status_of(job_id_of(plan.work, "report"), queue, parses_as_json(plan.work / "report.json"),
                           job_file(plan.work, "report", "log"));
  return state;
}

void print_state(const CampaignPlan& plan, const CampaignState& s, std::ostream& os) {
  os << "campaign " << plan.manifest.name << " in " << plan.work.string() << ": " << s.count(JobState::kDone)
     << " done, " << s.count(JobState::kRunning) << " running, " << s.count(JobState::kPending) << " pending, "
     << s.count(JobState::kFailed) << " failed, " << s.count(JobState::kNotSubmitted) << " not submitted of "
     << plan.realisations.size() << (s.scheduler ? "" : " (squeue does not answer: states from the work directory only)") << "\n";
  auto row = [&](const std::string& name, const JobStatus& j) {
    char head[160];
    std::snprintf(head, sizeof head, "  %-24s %-13s %-10s", name.c_str(), to_string(j.state).c_str(),
                  j.job_id.empty() ? "-" : j.job_id.c_str());
    os << head << (j.detail.empty() ? "" : "  " + j.detail) << "\n";
  };
  for (std::size_t i = 0; i < plan.realisations.size(); ++i) row(plan.realisations[i].name, s.realisations[i]);
  row("(fit and report)", s.report);
}

nlohmann::ordered_json to_json(const CampaignPlan& plan, const CampaignState& s) {
  auto entry = [](const std::string& name, const JobStatus& j) {
    return nlohmann::ordered_json{{"name", name},
                                  {"state", to_string(j.state)},
                                  {"job_id", j.job_id.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(j.job_id)},
                                  {"detail", j.detail}};
  };
  nlohmann::ordered_json j;
  j["campaign"] = plan.manifest.name;
  j["work"] = plan.work.string();
  j["scheduler"] = s.scheduler;
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < plan.realisations.size(); ++i) cases.push_back(entry(plan.realisations[i].name, s.realisations[i]));
  j["cases"] = cases;
  j["report"] = entry("report", s.report);
  return j;
}

}  // namespace rodflow::campaign
