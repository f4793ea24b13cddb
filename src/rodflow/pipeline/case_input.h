// The per-case analysis (analysis/case_analysis.h) of one case's frames, wherever they come from:
// a trajectory file (docs/trajectory-schema.md), or LIGGGHTS dump files read by the importer in
// memory (io/liggghts_import.h; a trajectory is written only when the import options name an
// output). `rodflow analyze` calls it for either.
//
// Dumps: when the last frame's timestep can be read from the end of the files
// (io/dump_tail.h, on another thread while the import reads the first frame), the analysis knows
// its window before the first frame and takes each frame as the import finishes it, while the
// workers parse the next ones; otherwise (gzip, a truncated last frame), or when a timestep goes
// back during the read, the frames are imported into memory (io/memory_trajectory.h) and analysed
// from there. Both give the same result.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "rodflow/analysis/case_analysis.h"
#include "rodflow/io/liggghts_import.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::pipeline {

struct CaseInput {
  std::filesystem::path trajectory;        // a trajectory file, when dumps is empty
  std::optional<io::ImportOptions> dumps;  // LIGGGHTS dumps, imported in memory
  std::filesystem::path scene;             // scene file with keys the input lacks (empty: none)
};

struct CaseOutcome {
  schema::TrajectoryHeader header;  // the input's, with the scene file's keys applied
  analysis::CaseResult result;
};

// Throws DataError for bad input (a dump's "FILE:LINE: reason", a trajectory's reader errors).
CaseOutcome analyze_case(const CaseInput& input, const analysis::AnalysisOptions& options);

}  // namespace rodflow::pipeline
