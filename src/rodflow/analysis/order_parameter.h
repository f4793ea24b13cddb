// The three definitions of the nematic order parameter S (paper Eq. 1, read three ways; the
// computations are in orientation.h, why there are three in docs/conventions.md):
//   planar      Eq. 1 literally, theta_p the in-plane angle to theta_bar;
//   director3d  theta_p the 3D angle to the director (cos theta_bar, 0, sin theta_bar);
//   qtensor     the largest eigenvalue of the Q tensor.
// The one enum for the S definition, used by analysis, fit (alpha = 1 - S^b, paper Eq. 2) and
// report, with its one pair of string conversions.
#pragma once
#include <array>
#include <string>
#include <string_view>

namespace rodflow::analysis {

enum class OrderParameter { kPlanar = 0, kDirector3d = 1, kQtensor = 2 };
inline constexpr std::array<OrderParameter, 3> kAllOrderParameters = {
    OrderParameter::kPlanar, OrderParameter::kDirector3d, OrderParameter::kQtensor};

std::string to_string(OrderParameter p);  // planar | director3d | qtensor
// Parses a word; returns false (leaving *out untouched) when it is not one of the names.
bool from_string(std::string_view word, OrderParameter* out);

}  // namespace rodflow::analysis

namespace rodflow::analysis {

// The one of three values (or columns) that belongs to the definition p.
template <class T>
const T& select_order(OrderParameter p, const T& planar, const T& director3d, const T& qtensor) {
  switch (p) {
    case OrderParameter::kPlanar: return planar;
    case OrderParameter::kDirector3d: return director3d;
    case OrderParameter::kQtensor: return qtensor;
  }
  return planar;
}

}  // namespace rodflow::analysis
