// String conversions of the S definition (order_parameter.h).
#include "rodflow/analysis/order_parameter.h"

namespace rodflow::analysis {

std::string to_string(OrderParameter p) {
  switch (p) {
    case OrderParameter::kPlanar: return "planar";
    case OrderParameter::kDirector3d: return "director3d";
    case OrderParameter::kQtensor: return "qtensor";
  }
  return "unknown";
}

bool from_string(std::string_view word, OrderParameter* out) {
  for (OrderParameter p : kAllOrderParameters) {
    if (word == to_string(p)) {
      *out = p;
      return true;
    }
  }
  return false;
}

}  // namespace rodflow::analysis
