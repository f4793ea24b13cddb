// What `rodflow bench dem` prints (see dem_speed.h): a JSON document, or a text table with a
// header line (scene, rounds, load average) and a footer explaining the columns. Per row: s/step
// with its standard error, grain-sphere-steps/s, s per grain-sphere step, the cost against the
// first clump count's, the ratio to the best LIGGGHTS row of the same size, CPU per step and the
// CPU share.
#pragma once
#include <string>

#include "rodflow/bench/dem_speed.h"

namespace rodflow::bench {

std::string dem_speed_json(const DemSpeedResult& r);
std::string dem_speed_table(const DemSpeedResult& r);

}  // namespace rodflow::bench
