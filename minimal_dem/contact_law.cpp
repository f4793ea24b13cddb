// Contact law settings from a scene (see contact_law.h).
#include "minimal_dem/contact_law.h"

namespace rodflow::dem {

ContactLaw ContactLaw::from_scene(const scene::Scene& s) {
  ContactLaw law;
  law.normal.kn = s.kn;
  law.normal.zeta = physics::damping_ratio(s.restitution);
  law.normal.rate = s.gamman_rate;
  law.tangential.kt = s.kt_over_kn * s.kn;
  law.effective_mass = s.effective_mass;
  law.damping_velocity = s.damping_velocity;
  return law;
}

}  // namespace rodflow::dem
