// The unit system of a LIGGGHTS/LAMMPS dump and its conversion to the trajectory's reduced units
// (docs/conventions.md: d, m, sqrt(d/g)), for `rodflow import liggghts --units`.
//
// - reduced: the dump is already in d, m, sqrt(d/g) (`units lj` with d = 1, g = 1, m = 1, as the
//   shipped dumps are); nothing is converted.
// - si: `units si` (m, kg, s). With the sphere diameter D (--diameter, m), the gravitational
//   acceleration G (--gravity, m/s^2) and the sphere mass M (kg; from --density rho as
//   rho pi D^3 / 6, else from the dump's mass column), each column is divided by its reduced
//   unit: positions, box bounds and radii by D; velocities by sqrt(G D); angular velocities by
//   sqrt(G / D) (times sqrt(D / G)); forces by M G; masses by M. Times divide by sqrt(D / G).
#pragma once
#include <string>

#include "rodflow/io/dump_reader.h"

namespace rodflow::io {

enum class DumpUnits { kReduced, kSi };
std::string to_string(DumpUnits units);                     // "reduced" | "si"
DumpUnits dump_units_from_string(const std::string& text);  // throws UsageError for another word

inline constexpr double kStandardGravity = 9.81;  // m/s^2: --gravity's default

// The SI size of the reduced units.
struct SiScale {
  double diameter = 0.0;              // d, m
  double gravity = kStandardGravity;  // g, m/s^2
  double mass = 0.0;                  // m, kg; 0: not known (forces and masses cannot be converted)

  double time() const;              // sqrt(d/g), s
  double velocity() const;          // sqrt(g d), m/s
  double angular_velocity() const;  // sqrt(g/d), 1/s
  double force() const;             // m g, N
};

// The mass of one sphere of diameter d and density rho (kg/m^3).
double sphere_mass(double diameter, double density);

// Positions, box bounds, radii, velocities and angular velocities of an SI frame into reduced units.
void kinematics_to_reduced(DumpFrame& frame, const SiScale& scale);
// Forces and masses (scale.mass > 0).
void dynamics_to_reduced(DumpFrame& frame, const SiScale& scale);

}  // namespace rodflow::io
