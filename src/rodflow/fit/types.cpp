// String conversions of the fit enums (types.h).
#include "rodflow/fit/types.h"

namespace rodflow::fit {

const char* to_string(OrderParameter p) {
  switch (p) {
    case OrderParameter::kPlanar: return "planar";
    case OrderParameter::kDirector3d: return "director3d";
    case OrderParameter::kQtensor: return "qtensor";
  }
  return "unknown";
}

const char* to_string(LossKind l) {
  switch (l) {
    case LossKind::kNone: return "none";
    case LossKind::kHuber: return "huber";
    case LossKind::kCauchy: return "cauchy";
  }
  return "unknown";
}

const char* to_string(ResidualKind r) {
  switch (r) {
    case ResidualKind::kAbsolute: return "absolute";
    case ResidualKind::kRelative: return "relative";
    case ResidualKind::kLog: return "log";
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

bool from_string(std::string_view word, LossKind* out) {
  for (LossKind l : {LossKind::kNone, LossKind::kHuber, LossKind::kCauchy}) {
    if (word == to_string(l)) {
      *out = l;
      return true;
    }
  }
  return false;
}

bool from_string(std::string_view word, ResidualKind* out) {
  for (ResidualKind r : {ResidualKind::kAbsolute, ResidualKind::kRelative, ResidualKind::kLog}) {
    if (word == to_string(r)) {
      *out = r;
      return true;
    }
  }
  return false;
}

}  // namespace rodflow::fit
