// Consumer of the installed rodflow package (tests/install): prints the sphere count of the
// R = 2 clump template (rodflow::geometry, linked through rodflow::core or pkg-config).
#include <iostream>

#include "rodflow/geometry/clump_template.h"
#include "rodflow/version.h"

int main() {
  const rodflow::geometry::ClumpTemplate clump = rodflow::geometry::make_clump_template(2.0);
  std::cout << "rodflow " << rodflow::kVersion << ": R = 2 clump of " << clump.spheres << " spheres\n";
  return 0;
}
