// What `rodflow bench dem` prints (see dem_speed.h): a JSON document, or a text table with a
// header line (scene, rounds, load average) and a footer explaining the columns. Per row: s/step
// with its standard error, grain-sphere-steps/s, s per grain-sphere step, the cost against the
// first clump count's, the ratio to the best LIGGGHTS row of the same size, CPU per step and the
// CPU share. Then every round's ratio of LIGGGHTS (1 rank) to minimal_dem, the scaling table
// (tiled beds: cost per grain-sphere step against the first clump count's, peak memory per grain
// sphere) and the memory line of both engines.
#pragma once
#include <string>
#include <vector>

#include "rodflow/bench/dem_speed.h"

namespace rodflow::bench {

// One round of one minimal_dem row against the 1-rank LIGGGHTS row of the same round and size.
struct RoundRatio {
  int clumps = 0, round = 0, threads = 0;
  double liggghts = 0, minimal_dem = 0;  // s/step
};
std::vector<RoundRatio> round_ratios(const DemSpeedResult& r);

std::string dem_speed_json(const DemSpeedResult& r);
std::string dem_speed_table(const DemSpeedResult& r);

}  // namespace rodflow::bench
