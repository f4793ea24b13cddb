// `rodflow reproduce --executor slurm` (src/rodflow/campaign/slurm_executor.h) against a real,
// private, single-node Slurm started by this test from the Debian packages (slurm-wlm, munge;
// scripts/setup-deps.sh): a munge key (0400), a munged on its own socket, slurmctld and slurmd in
// the foreground (-D) with a slurm.conf in a temporary directory on free loopback ports; every
// daemon is stopped by its PID when the test ends, failed or not. The test submits a tiny
// campaign (six realisations: four tiny minimal_dem simulations, one of them long, a LIGGGHTS case
// on 2 ranks run with srun in a job of 2 tasks, and a shipped dump), watches one run (--status: running with its
// progress line), cancels it with scancel, reruns the submission (only that realisation is
// submitted again and resumes from its checkpoint), waits for the fit and report job and checks
// that the report's numbers equal those of the same campaign under --executor local (mpirun for
// LIGGGHTS), and LIGGGHTS's trajectory too.
// Also, without Slurm: the job scripts and the manifest's resources and [executor.slurm].
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "rodflow/campaign/runner.h"
#include "rodflow/campaign/slurm_executor.h"
#include "rodflow/common/error.h"
#include "rodflow/schema/h5md_file.h"
#include "test_util.h"

namespace rodflow::campaign {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
std::string tail(const fs::path& p, std::size_t n = 1500) {
  const std::string t = read(p);
  return t.size() > n ? t.substr(t.size() - n) : t;
}

// test_campaign's tiny campaign (tiny CS cells, seconds each, and the shipped LIGGGHTS CS dump,
// which carries the fit of such short runs), slow, a report row out of the fit that runs long
// enough to be cancelled after its first checkpoints (every 10 output intervals = 0.5 time
// units), and lmp, test_campaign's LIGGGHTS case on 2 ranks (srun --mpi=pmix: Debian's Open MPI
// needs Slurm's PMIx plugin).
std::string tiny_manifest() {
  return "campaign = \"tiny\"\ntitle = \"Tiny campaign\"\n"
         "[defaults.scene]\nlx = 4.5\nly = 5.0\nsettle_time = 0.3\nrun_time = 0.3\noutput_interval = 0.05\n"
         "initial_alignment = \"aligned\"\n"
         "[defaults.analysis]\nstrain_kinematic = 0\nstrain_orientation = 0\nmin_bodies = 1\n"
         "[defaults.fit]\nbootstrap = 40\nkeep_drifting = true\n"
         "[defaults.resources]\ncpus = 1\ntime = \"0:30:00\"\n"
         "[[case]]\nname = \"a\"\npreset = \"cs\"\nscene = { aspect_ratio = 1.0 }\n"
         "[[case]]\nname = \"b\"\npreset = \"cs\"\nreplicas = 2\nscene = { aspect_ratio = 2.0 }\n"
         "[[case]]\nname = \"slow\"\npreset = \"cs\"\nfit = false\nscene = { aspect_ratio = 2.0, run_time = 1.0 }\n"
         "resources = { time = \"10\" }\n"
         "[[case]]\nname = \"lmp\"\npreset = \"cs\"\nengine = \"liggghts\"\nranks = 2\n"
         "scene = { aspect_ratio = 2.0, lx = 12.0, n_particles = 60, kn = 5e5, dt = 2e-4, settle_time = 6.0, "
         "run_time = 1.0, output_interval = 0.25, initial_alignment = \"random\" }\n"
         "[[case]]\nname = \"lig\"\ndumps = [\"liggghts/cs_clump_R2/dump.cs_clump.txt.gz\"]\nimport = { dt = 2e-5 }\n"
         "analysis = { shear_start = 7.0 }\n"
         "[executor.slurm]\nsrun = [\"--mpi=pmix\"]\n";
}

TEST(SlurmJobs, ScriptsCarryTheManifestsResourcesAndRunTheLocalExecutorsCommands) {
  TempDir dir;
  write(dir / "tiny.toml", tiny_manifest() + "partition = \"short\"\nsbatch = [\"--qos=low\"]\n");
  RunnerOptions o;
  o.campaign = (dir / "tiny.toml").string();
  o.work = dir / "work";
  o.output = dir / "report";
  o.slurm.account = "proj42";
  o.progress_interval = 5;
  CampaignPlan plan;
  plan_campaign(o, plan);
  ASSERT_EQ(plan.realisations.size(), 6u);
  const std::string slow = format_job_script(realisation_job(plan, plan.realisations[3], o, true));
  for (const char* line : {"#SBATCH --cpus-per-task=1\n", "#SBATCH --time=10\n", "#SBATCH --partition=short\n",
                           "#SBATCH --account=proj42\n", "#SBATCH --qos=low\n", "#SBATCH --open-mode=append\n",
                           "#SBATCH --job-name=tiny.slow\n"})
    EXPECT_NE(slow.find(line), std::string::npos) << line << slow;
  EXPECT_NE(slow.find("'simulate' '" + (dir / "work" / "slow.scene.toml").string() + "' '-o' '" +
                      (dir / "work" / "slow.h5").string() + "' '--json' '--threads' '1' '--progress-interval' '5' "
                      "'--checkpoint' '" + (dir / "work" / "slow.checkpoint.h5").string() + "' '--resume' > '" +
                      (dir / "work" / "slow.simulate.json").string() + "'"),
            std::string::npos)
      << slow;
  EXPECT_NE(slow.find("'analyze' '" + (dir / "work" / "slow.h5").string() + "' '-o' '" +
                      (dir / "work" / "slow.analysis.h5").string() + "' '--json' '--group' 'slow' '--replica' '1'"),
            std::string::npos)
      << slow;
  // A complete trajectory is analysed only; the defaults' time limit applies where the case sets none.
  const std::string a = format_job_script(realisation_job(plan, plan.realisations[0], o, false));
  EXPECT_EQ(a.find("'simulate'"), std::string::npos) << a;
  EXPECT_NE(a.find("#SBATCH --time=0:30:00\n"), std::string::npos) << a;
  // The LIGGGHTS case: 2 tasks of one cpu (not the defaults' cpus), LIGGGHTS under srun with the
  // manifest's srun options, then the import of its dumps and the analysis, as the local executor.
  const std::string lmp = format_job_script(realisation_job(plan, plan.realisations[4], o, true));
  const fs::path w = dir / "work";
  for (const std::string& line :
       {std::string("#SBATCH --ntasks=2\n#SBATCH --cpus-per-task=1\n"),
        "'deck' '" + (w / "lmp.scene.toml").string() + "' '-o' '" + (w / "lmp.liggghts").string() +
            "' '--name' 'lmp' '--ranks' '2' '--run' '--launcher' 'srun' '--launcher-arg=--mpi=pmix' '--json' "
            "'--progress-interval' '5' > '" + (w / "lmp.liggghts.json").string() + "'\n",
        "'import' 'liggghts' '" + (w / "lmp.liggghts" / "dump.lmp.*.txt").string() + "' '-o' '" + (w / "lmp.h5").string() +
            "' '--json' '--dt' '2e-04' '--scene' '" + (w / "lmp.scene.toml").string() +
            "' '--progress-interval' '5' > '" + (w / "lmp.import.json").string() + "'\n",
        "'--group' 'lmp' '--replica' '1' '--scene' '" + (w / "lmp.scene.toml").string() + "' '--shear-start' '6'"})
    EXPECT_NE(lmp.find(line), std::string::npos) << line << lmp;
  for (std::size_t i = 0; i < plan.realisations.size(); ++i) {  // the commands of the local executor's kind
    std::vector<SelfCommand> produce = realisation_job(plan, plan.realisations[i], o, true).commands;
    EXPECT_EQ(produce.back().args, analyze_command(plan.realisations[i]).args) << plan.realisations[i].name;
  }
  const std::string report = format_job_script(report_job(plan, o));
  EXPECT_NE(report.find("'reproduce' '--campaign' '" + (dir / "tiny.toml").string() + "'"), std::string::npos) << report;
  EXPECT_NE(report.find("'--report-only'"), std::string::npos) << report;

  write(dir / "bad.toml", tiny_manifest() + "queue = \"x\"\n");  // in [executor.slurm]
  o.campaign = (dir / "bad.toml").string();
  CampaignPlan bad;
  try {
    plan_campaign(o, bad);
    ADD_FAILURE() << "an unknown [executor.slurm] key is an error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml: executor.slurm.queue: unknown key"), std::string::npos) << e.what();
  }
  write(dir / "bad.toml", tiny_manifest() + "[[case]]\nname = \"c\"\npreset = \"cs\"\nresources = { cpus = 0 }\n");
  try {
    plan_campaign(o, bad);
    ADD_FAILURE() << "cpus = 0 is an error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("case 'c'.resources.cpus"), std::string::npos) << e.what();
  }
}

// ---- the private Slurm ----

bool on_path(const std::string& program) {
  return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0;
}

int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  int port = -1;
  if (bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  close(s);
  return port;
}

// Output (stdout and stderr) and exit code of a shell command.
int shell(const std::string& cmd, std::string* out = nullptr) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::string text;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) text.append(buf, n);
  const int status = pclose(pipe);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// munged, slurmctld and slurmd as children of this process (foreground mode), stopped by PID.
class PrivateSlurm {
 public:
  explicit PrivateSlurm(const fs::path& dir) : dir_(dir) {
    for (const char* d : {"state", "spool", "log"}) fs::create_directories(dir_ / d);
    std::ofstream(dir_ / "munge.key", std::ios::binary) << std::string(1024, 'k') + std::to_string(getpid());
    chmod((dir_ / "munge.key").c_str(), 0400);
    const std::string user = getuid() == 0 ? "root" : std::string(getenv("USER") ? getenv("USER") : "");
    std::ostringstream c;
    c << "ClusterName=rodflowtest\nSlurmctldHost=localhost\nSlurmctldPort=" << free_port()
      << "\nSlurmdPort=" << free_port() << "\nSlurmUser=" << user << "\nSlurmdUser=" << user
      << "\nAuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << (dir_ / "munge.sock").string()
      << "\nStateSaveLocation=" << (dir_ / "state").string() << "\nSlurmdSpoolDir=" << (dir_ / "spool").string()
      << "\nSlurmctldPidFile=" << (dir_ / "slurmctld.pid").string() << "\nSlurmdPidFile=" << (dir_ / "slurmd.pid").string()
      << "\nSlurmctldLogFile=" << log("slurmctld").string() << "\nSlurmdLogFile=" << log("slurmd").string()
      << "\nSelectType=select/cons_tres\nSelectTypeParameters=CR_Core\nProctrackType=proctrack/linuxproc\n"
         "TaskPlugin=task/none\nJobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
         "JobCompType=jobcomp/none\nMpiDefault=none\nReturnToService=2\nSlurmdTimeout=300\nInactiveLimit=0\n"
         "KillWait=5\nMinJobAge=600\nSchedulerParameters=sched_interval=1\n"
         "NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
         "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
    write(conf(), c.str());
    setenv("SLURM_CONF", conf().c_str(), 1);
    start({"munged", "-F", "--socket=" + (dir_ / "munge.sock").string(), "--key-file=" + (dir_ / "munge.key").string(),
           "--pid-file=" + (dir_ / "munged.pid").string(), "--log-file=" + log("munged").string(),
           "--seed-file=" + (dir_ / "munged.seed").string(), "--force"});
    if (!wait_for([&] { return fs::exists(dir_ / "munge.sock"); }, 20)) {
      fail("munged", "no socket");
      return;
    }
    start({"slurmctld", "-D", "-f", conf().string()});
    if (!wait_for([&] { return shell("scontrol ping") == 0; }, 30)) {
      fail("slurmctld", "scontrol ping fails");
      return;
    }
    start({"slurmd", "-D", "-f", conf().string()});
    if (!wait_for([&] {
          std::string out;
          shell("sinfo -h -o %T", &out);
          return out.rfind("idle", 0) == 0;
        }, 60)) {
      fail("slurmd", "the node is not idle");
      return;
    }
    ready_ = true;
  }

  ~PrivateSlurm() {
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) {
      kill(*it, SIGTERM);
      int status = 0;
      for (int k = 0; k < 100 && waitpid(*it, &status, WNOHANG) == 0; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (waitpid(*it, &status, WNOHANG) == 0) {
        kill(*it, SIGKILL);
        waitpid(*it, &status, 0);
      }
    }
    unsetenv("SLURM_CONF");
  }

  bool ready() const { return ready_; }
  const std::string& why_not() const { return why_; }

  static bool wait_for(const std::function<bool()>& ok, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (ok()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return ok();
  }

 private:
  fs::path conf() const { return dir_ / "slurm.conf"; }
  fs::path log(const std::string& daemon) const { return dir_ / "log" / (daemon + ".log"); }

  void start(const std::vector<std::string>& argv) {
    const pid_t pid = fork();
    if (pid == 0) {
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      const std::string out = (dir_ / "log" / (argv[0] + ".out")).string();
      freopen(out.c_str(), "w", stdout);
      freopen(out.c_str(), "a", stderr);
      execvp(args[0], args.data());
      _exit(127);
    }
    if (pid > 0) pids_.push_back(pid);
  }

  void fail(const std::string& daemon, const std::string& what) {
    why_ = daemon + " did not start (" + what + "): " + tail(log(daemon), 600) + tail(dir_ / "log" / (daemon + ".out"), 400);
  }

  fs::path dir_;
  std::vector<pid_t> pids_;
  bool ready_ = false;
  std::string why_;
};

nlohmann::json json_of(const std::string& out) {
  const auto brace = out.find("{\n");
  return brace == std::string::npos ? nlohmann::json() : nlohmann::json::parse(out.substr(brace), nullptr, false);
}

TEST(SlurmExecutor, TinyCampaignThroughAPrivateSlurmResumesACancelledJobAndReportsAsTheLocalExecutor) {
  for (const char* p : {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "scancel", "srun"})
    if (!on_path(p)) GTEST_SKIP() << p << " is not installed (scripts/setup-deps.sh installs slurm-wlm and munge)";
  if (const std::string why = test::why_no_liggghts_on_two_ranks(); !why.empty())
    GTEST_SKIP() << why << ": the campaign's LIGGGHTS case cannot run";
  TempDir dir;
  const PrivateSlurm slurm(dir.path() / "slurm");
  if (!slurm.ready()) GTEST_SKIP() << "a private Slurm cannot run here: " << slurm.why_not();
  std::string probe;
  if (shell("srun --mpi=pmix -n 2 true", &probe) != 0)
    GTEST_SKIP() << "srun --mpi=pmix cannot start 2 tasks here (Debian: libpmix-dev, scripts/setup-deps.sh): " << probe;
  write(dir / "tiny.toml", tiny_manifest());
  const fs::path work = dir / "work";
  const std::string campaign = "reproduce --campaign '" + (dir / "tiny.toml").string() + "' --work '" + work.string() +
                               "' -o '" + (dir / "report_slurm").string() + "'";
  std::string out;
  ASSERT_EQ(test::run_rodflow(campaign + " --executor slurm --progress-interval 0.5 --json", &out), 0) << out;
  nlohmann::json sub = json_of(out);
  ASSERT_TRUE(sub.is_object()) << out;
  EXPECT_EQ(sub["submitted"].size(), 6u) << out;
  EXPECT_TRUE(sub["report_job"].is_string()) << out;

  // slow runs: --status shows it running with its last progress line; cancelled after a checkpoint.
  const auto state_of = [&](const std::string& name) {
    std::string text;
    test::run_rodflow(campaign + " --status --json", &text);
    const nlohmann::json j = json_of(text);
    if (!j.is_object()) return nlohmann::json();
    if (name == "report") return j["report"];
    for (const auto& c : j["cases"])
      if (c["name"] == name) return c;
    return nlohmann::json();
  };
  ASSERT_TRUE(PrivateSlurm::wait_for([&] {
    const nlohmann::json s = state_of("slow");
    return fs::exists(work / "slow.checkpoint.h5") && s.is_object() && s["state"] == "running" &&
           s["detail"].get<std::string>().find("rodflow simulate: [") != std::string::npos;
  }, 240)) << state_of("slow").dump() << tail(work / "slow.job.log");
  const std::string slow_job = state_of("slow")["job_id"];
  ASSERT_EQ(std::system(("scancel " + slow_job).c_str()), 0);
  ASSERT_TRUE(PrivateSlurm::wait_for([&] { return state_of("slow")["state"] == "failed"; }, 60))
      << state_of("slow").dump();
  ASSERT_EQ(test::run_rodflow(campaign + " --status", &out), 0) << out;
  EXPECT_NE(out.find("slow"), std::string::npos) << out;
  EXPECT_NE(out.find("failed"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(work / "slow.checkpoint.h5"));

  // The rerun submits what is missing or failed only: slow (the others are done).
  ASSERT_TRUE(PrivateSlurm::wait_for([&] {
    for (const char* name : {"a", "b.r1", "b.r2", "lmp", "lig"})
      if (state_of(name)["state"] != "done") return false;
    return true;
  }, 300)) << state_of("a").dump() << state_of("b.r2").dump() << state_of("lmp").dump() << tail(work / "lmp.job.log");
  // LIGGGHTS ran as one MPI run of 2 ranks under srun, inside its job of 2 tasks.
  const nlohmann::json lmp = nlohmann::json::parse(read(work / "lmp.liggghts.json"));
  EXPECT_EQ(lmp["liggghts"]["command"], "srun --mpi=pmix -n 2 liggghts -in in.lmp -log log.lmp");
  EXPECT_EQ(lmp["liggghts"]["procs"], 2);
  ASSERT_EQ(test::run_rodflow(campaign + " --executor slurm --progress-interval 0.5 --json", &out), 0) << out;
  sub = json_of(out);
  ASSERT_EQ(sub["submitted"].size(), 1u) << out;
  EXPECT_EQ(sub["submitted"][0]["name"], "slow");
  EXPECT_EQ(sub["done"], 5);
  ASSERT_TRUE(PrivateSlurm::wait_for([&] {
    const auto s = state_of("report")["state"];
    return s == "done" || s == "failed";
  }, 420)) << state_of("report").dump() << tail(work / "slow.job.log");
  ASSERT_EQ(state_of("report")["state"], "done") << state_of("report").dump() << tail(work / "report.job.log");
  const nlohmann::json resumed = nlohmann::json::parse(read(work / "slow.simulate.json"));
  EXPECT_TRUE(resumed["resumed_from_time"].is_number()) << "resumed from its checkpoint: " << resumed.dump();
  EXPECT_NE(read(work / "slow.job.log").find("resuming"), std::string::npos) << tail(work / "slow.job.log");

  // The same campaign under the local executor: the same report numbers.
  ASSERT_EQ(test::run_rodflow("reproduce --campaign '" + (dir / "tiny.toml").string() + "' --work '" +
                                  (dir / "work_local").string() + "' -o '" + (dir / "report_local").string() + "' --quiet",
                              &out),
            0)
      << out;
  const nlohmann::json fs_ = nlohmann::json::parse(read(work / "fit.json"));
  const nlohmann::json fl = nlohmann::json::parse(read(dir / "work_local" / "fit.json"));
  EXPECT_EQ(fs_["summary"], fl["summary"]);
  EXPECT_EQ(fs_["b"], fl["b"]);
  for (const char* f : {"cases.csv", "case_spread.csv", "b_by_definition.csv", "b_by_derivative.csv", "relations.csv"})
    EXPECT_EQ(read(dir / "report_slurm" / f), read(dir / "report_local" / f)) << f;
  // The LIGGGHTS case too, bit for bit: the same deck on the same 2-rank decomposition, srun or
  // mpirun (a sum over two ranks is one addition, whichever rank adds).
  const auto last_frame = [](const fs::path& p) {
    const schema::TrajectoryReader r(p);
    schema::Frame last;
    r.for_each(r.frames() - 1, r.frames(), [&](const schema::Frame& f) { last = f; });
    return last;
  };
  const schema::Frame batch = last_frame(work / "lmp.h5"), local = last_frame(dir / "work_local" / "lmp.h5");
  EXPECT_EQ(batch.step, local.step);
  EXPECT_EQ(batch.position, local.position);
  EXPECT_EQ(batch.angular_velocity, local.angular_velocity);
  const auto engine_of = [&](const fs::path& csv) {
    std::istringstream rows(read(csv));
    std::string line, found;
    while (std::getline(rows, line))
      if (line.rfind("lmp,", 0) == 0) found = line.substr(0, line.find(",simulated,"));
    return found;
  };
  EXPECT_EQ(engine_of(dir / "report_slurm" / "campaign.csv"), "lmp,lmp,1,1,cs,liggghts,1");
  EXPECT_EQ(engine_of(dir / "report_local" / "campaign.csv"), "lmp,lmp,1,1,cs,liggghts,1");
}

}  // namespace
}  // namespace rodflow::campaign
