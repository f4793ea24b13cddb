// One trajectory frame of a minimal_dem run: state, walls and observables (frame_observables.h).
#include "rodflow/run/frame_observables.h"

namespace rodflow::run {

double total_energy(const dem::System& sys) {
  return sys.kinetic_energy() + sys.rotational_energy() + sys.potential_energy() + sys.elastic_energy();
}

void fill_frame(const dem::Run& run, double e0, schema::Frame& f) {
  const dem::System& sys = run.system();
  f.step = sys.steps_done();
  f.time = sys.time();
  const auto& dom = sys.domain();
  const bool custom = run.scene().kind == scene::Kind::kCustom;
  f.box_edges = {dom.length(0), custom ? dom.length(1) : run.scene().ly, custom ? dom.length(2) : run.top_height()};
  const bool periodic = dom.periodic[0] || dom.periodic[1] || dom.periodic[2];
  for (std::size_t b = 0; b < sys.bodies(); ++b) {
    const dem::Vec3 x = sys.position()[b], v = sys.velocity()[b], w = sys.angular_velocity(b);
    const dem::Quat q = sys.orientation()[b];
    for (int a = 0; a < 3; ++a) {
      f.position[3 * b + a] = x[a];
      f.velocity[3 * b + a] = v[a];
      f.angular_velocity[3 * b + a] = w[a];
    }
    f.orientation[4 * b] = q.w;
    f.orientation[4 * b + 1] = q.x;
    f.orientation[4 * b + 2] = q.y;
    f.orientation[4 * b + 3] = q.z;
    if (periodic)
      for (int a = 0; a < 3; ++a) f.image[3 * b + a] = sys.image()[b][a];
  }
  double top_z = 0, top_fz = 0;
  for (std::size_t k = 0; k < run.walls().size(); ++k) {
    const auto& wr = run.walls()[k];
    const dem::WallReport r = wr.bumpy ? sys.bumpy_report(wr.index) : sys.plane_report(wr.index);
    f.walls[k].position = {r.position.x, r.position.y, r.position.z};
    f.walls[k].velocity = {r.velocity.x, r.velocity.y, r.velocity.z};
    f.walls[k].force = {r.force.x, r.force.y, r.force.z};
    if (wr.name == "top") {
      top_z = r.position.z;
      top_fz = r.force.z;
    }
  }
  const double ke = sys.kinetic_energy(), re = sys.rotational_energy(), pe = sys.potential_energy(),
               el = sys.elastic_energy(), ww = sys.wall_work(), gw = sys.gravity_work();
  // Energy put in by the walls and by the changes of gravity minus the grains' energy change =
  // dissipated (damping, friction, and the integrator's error).
  const double dis = e0 + ww + gw - (ke + re + pe + el);
  f.observables = {ke, re, pe, el, ww, gw, dis, sys.max_overlap(), static_cast<double>(sys.contacts()), top_z, top_fz};
}

}  // namespace rodflow::run
