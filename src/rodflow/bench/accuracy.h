// `rodflow bench accuracy`: error against run time, as a report directory (report.md, one CSV per
// table, log-log figures) of up to three studies:
//   time step  accuracy_time_step.h: contact errors and the energy ledger against dt;
//   statistics accuracy_statistics.h: S, theta_bar, k (and b) against the averaging window;
//   stiffness  accuracy_stiffness.h: the rigid limit and its cost, kn = 5e4 ... 5e7.
// The runs are done by this binary's own `rodflow simulate` (so the report measures what users run).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace rodflow::bench {

enum class AccuracyStudy { kTimeStep, kStatistics, kStiffness };
std::string to_string(AccuracyStudy s);                          // "dt", "stats", "stiffness"
AccuracyStudy accuracy_study_from_string(const std::string& s);  // UsageError when unknown

struct AccuracyOptions {
  std::string output = "reports/accuracy";  // report directory (replaced as a whole)
  std::vector<std::string> trajectories;    // for the statistics study (empty: see accuracy_statistics.h)
  std::vector<AccuracyStudy> studies = {AccuracyStudy::kTimeStep, AccuracyStudy::kStatistics, AccuracyStudy::kStiffness};
  bool quick = false;      // shorter runs (about a third of the time)
  bool keep_work = false;  // keep the work directory (scenes, trajectories)
  int threads = 0;         // OpenMP threads of the runs (0: all cores)
  int replicas = 1;        // statistics study: realisations (seeds 1..N) of each cell run here
  std::vector<double> cell_lengths = {21.0};  // statistics study: Lx of the cells run here
  bool IsValid(std::string* why) const;  // the message names the field
};

struct AccuracyOutcome {
  std::size_t studies = 0;
  double wall_seconds = 0;
};

// Runs the studies asked for (each once, in the order above) and writes the report; command_line is its provenance.
AccuracyOutcome run_accuracy(const AccuracyOptions& o, const std::string& command_line);

}  // namespace rodflow::bench
