// The reduced units of a trajectory file (docs/conventions.md, docs/trajectory-schema.md
// "Units") as H5MD units-module strings: the `unit` attribute of each dataset with a physical
// dimension, and the unit system named in /h5md/modules/units. The system has three symbols:
// d (the sphere diameter), m (the sphere mass) and tau = sqrt(d/g), each described by an
// attribute of that name in the units group (and by <symbol>_si = "0.002 m" when the physical
// scale is known); a unit string is a product of symbols with signed integer powers ("d tau-1"),
// as the units module writes them. Datasets without a dimension (quaternions, image counts,
// contact counts) carry no unit attribute.
#pragma once
#include <string>

namespace rodflow::schema::units {

inline constexpr const char* kSystem = "rodflow reduced";
inline constexpr int kModuleVersion[2] = {1, 0};  // of the H5MD units module

inline constexpr const char* kLength = "d";
inline constexpr const char* kMass = "m";
inline constexpr const char* kTime = "tau";
inline constexpr const char* kVelocity = "d tau-1";
inline constexpr const char* kAngularVelocity = "tau-1";
inline constexpr const char* kForce = "m d tau-2";     // m g
inline constexpr const char* kEnergy = "m d+2 tau-2";  // m g d
inline constexpr const char* kMomentOfInertia = "m d+2";
inline constexpr const char* kNone = "";  // dimensionless: no attribute

// The unit of a per-frame observable by name (run/trajectory_header.h, the importer); kNone for
// counts and for names this table does not know.
inline std::string observable_unit(const std::string& name) {
  if (name == "max_overlap" || name == "top_z") return kLength;
  if (name == "top_force_z") return kForce;
  if (name == "contacts") return kNone;
  const std::string energy = "_energy", work = "_work";
  auto ends_with = [&](const std::string& tail) {
    return name.size() >= tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends_with(energy) || ends_with(work)) return kEnergy;
  return kNone;
}

}  // namespace rodflow::schema::units
