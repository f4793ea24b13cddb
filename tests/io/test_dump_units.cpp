// Dump units (io/dump_units.h): the SI size of the reduced units and the conversion of each column
// of a dump frame, checked against values worked out by hand for d = 2 mm, g = 9.81 m/s^2 and
// rho = 2500 kg/m^3; the names of the unit systems.
#include <gtest/gtest.h>

#include <cmath>

#include "rodflow/common/error.h"
#include "rodflow/io/dump_units.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

// Hand values: sqrt(0.002 / 9.81) = 0.01427843123, sqrt(9.81 * 0.002) = 0.1400714104,
// m = 2500 pi 0.002^3 / 6 = 1.0471975512e-05 kg; quoted to 10-11 digits.
constexpr double kTenDigits = 1e-9;  // the hand values carry 10 significant digits or more

TEST(DumpUnits, SiSizesOfTheReducedUnits) {
  SiScale s;
  s.diameter = 0.002;
  s.mass = sphere_mass(0.002, 2500.0);
  EXPECT_EQ(s.gravity, 9.81);
  EXPECT_NEAR(s.time() / 0.01427843123, 1.0, kTenDigits);
  EXPECT_NEAR(s.velocity() / 0.1400714104, 1.0, kTenDigits);
  EXPECT_NEAR(s.angular_velocity() * 0.01427843123, 1.0, kTenDigits);
  EXPECT_NEAR(s.mass / 1.0471975512e-05, 1.0, kTenDigits);
  EXPECT_NEAR(s.force() / (1.0471975512e-05 * 9.81), 1.0, kTenDigits);
}

TEST(DumpUnits, EachColumnDividedByItsUnit) {
  SiScale s;
  s.diameter = 0.002;
  s.mass = 2e-5;
  DumpFrame f;
  f.lo = {0.0, -0.002, 0.004};
  f.hi = {0.042, 0.02, 0.1};
  f.x = {0.001, 0.003, 0.005};
  f.radius = {0.001};
  f.v = {s.velocity(), -2 * s.velocity(), 0.0};
  f.omega = {s.angular_velocity(), 0.0, 3 * s.angular_velocity()};
  f.f = {s.force(), 0.0, -4 * s.force()};
  f.mass = {2.5 * s.mass};
  kinematics_to_reduced(f, s);
  EXPECT_NEAR(f.lo[1], -1.0, test::kRoundOff);
  EXPECT_NEAR(f.hi[0], 21.0, test::kRoundOff);
  EXPECT_NEAR(f.hi[2], 50.0, test::kRoundOff);
  EXPECT_NEAR(f.x[2], 2.5, test::kRoundOff);
  EXPECT_NEAR(f.radius[0], 0.5, test::kRoundOff);
  EXPECT_NEAR(f.v[1], -2.0, test::kRoundOff);
  EXPECT_NEAR(f.omega[2], 3.0, test::kRoundOff);
  EXPECT_EQ(f.f[2], -4 * s.force());  // forces and masses wait for the mass scale
  dynamics_to_reduced(f, s);
  EXPECT_NEAR(f.f[0], 1.0, test::kRoundOff);
  EXPECT_NEAR(f.f[2], -4.0, test::kRoundOff);
  EXPECT_NEAR(f.mass[0], 2.5, test::kRoundOff);
}

TEST(DumpUnits, Names) {
  EXPECT_EQ(dump_units_from_string("si"), DumpUnits::kSi);
  EXPECT_EQ(dump_units_from_string("reduced"), DumpUnits::kReduced);
  EXPECT_EQ(to_string(DumpUnits::kSi), "si");
  EXPECT_THROW(dump_units_from_string("lj"), UsageError);
}

}  // namespace
}  // namespace rodflow::io
