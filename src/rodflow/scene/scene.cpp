// Scene kinds and the enums' text forms, the drive of each kind, and the presets with the
// paper's values (scene.h; paper Sec. II and App. B).
#include "rodflow/scene/scene.h"

#include "rodflow/common/error.h"

namespace rodflow::scene {

std::string to_string(Kind k) {
  switch (k) {
    case Kind::kCs: return "cs";
    case Kind::kSs: return "ss";
    case Kind::kSsh: return "ssh";
    case Kind::kCustom: return "custom";
  }
  return "?";
}
Kind kind_from_string(const std::string& s) {
  if (s == "cs") return Kind::kCs;
  if (s == "ss") return Kind::kSs;
  if (s == "ssh") return Kind::kSsh;
  if (s == "custom") return Kind::kCustom;
  throw UsageError("unknown scene kind '" + s + "' (cs | ss | ssh | custom)");
}
std::string to_string(EffectiveMass m) { return m == EffectiveMass::kTranslational ? "translational" : "contact_point"; }
EffectiveMass effective_mass_from_string(const std::string& s) {
  if (s == "translational") return EffectiveMass::kTranslational;
  if (s == "contact_point") return EffectiveMass::kContactPoint;
  throw UsageError("unknown effective mass '" + s + "' (translational | contact_point)");
}
std::string to_string(DampingVelocity v) { return v == DampingVelocity::kPredicted ? "predicted" : "half_step"; }
DampingVelocity damping_velocity_from_string(const std::string& s) {
  if (s == "predicted") return DampingVelocity::kPredicted;
  if (s == "half_step") return DampingVelocity::kHalfStep;
  throw UsageError("unknown damping velocity '" + s + "' (predicted | half_step)");
}
std::string to_string(Alignment a) { return a == Alignment::kRandom ? "random" : "aligned"; }
Alignment alignment_from_string(const std::string& s) {
  if (s == "random") return Alignment::kRandom;
  if (s == "aligned") return Alignment::kAligned;
  throw UsageError("unknown initial alignment '" + s + "' (random | aligned)");
}

std::string to_string(TopWallLoad l) { return l == TopWallLoad::kWeight ? "weight" : "pressure"; }
TopWallLoad top_wall_load_from_string(const std::string& s) {
  if (s == "weight") return TopWallLoad::kWeight;
  if (s == "pressure") return TopWallLoad::kPressure;
  throw UsageError("unknown top wall load '" + s + "' (weight | pressure)");
}

std::string Scene::drive() const {
  switch (kind) {
    case Kind::kCs: return "bottom";
    case Kind::kSs: return "top";
    case Kind::kSsh: return "top";  // gravity-driven, v_x grows towards the free surface as in ss
    case Kind::kCustom: return "none";
  }
  return "none";
}

Scene preset(Kind kind) {
  Scene s;
  s.kind = kind;
  switch (kind) {
    case Kind::kCs: break;  // the struct defaults are the paper's CS base case
    case Kind::kSs:         // App. B: Lx = 40d, Ly = 10d, periodic x and y, top driven, M~ = 1.2
      s.lx = 40.0;
      break;
    case Kind::kSsh:  // App. B: Lx = 20d, Ly = 10d, 6000 particles, psi = 42, 47, 52 deg
      s.lx = 20.0;
      s.n_particles = 6000;
      s.psi_deg = 42.0;
      s.prep_time = 50.0;
      s.initial_alignment = Alignment::kAligned;
      break;
    case Kind::kCustom:
      s.settle_time = 0.0;
      s.run_time = 1.0;
      s.output_interval = 0.1;
      break;
  }
  return s;
}

}  // namespace rodflow::scene
