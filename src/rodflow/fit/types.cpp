// String conversions of the fit enums (types.h).
#include "rodflow/fit/types.h"

namespace rodflow::fit {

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

const char* to_string(CiMethod m) {
  switch (m) {
    case CiMethod::kJackknifeT: return "jackknife-t";
    case CiMethod::kBootstrapT: return "bootstrap-t";
    case CiMethod::kCovariance: return "covariance";
    case CiMethod::kFixed: return "fixed";
  }
  return "unknown";
}

const char* to_string(CollapseForm f) {
  switch (f) {
    case CollapseForm::kPower: return "power";
    case CollapseForm::kComplement: return "complement";
    case CollapseForm::kLinear: return "linear";
  }
  return "unknown";
}

namespace {
template <class E, std::size_t N>
bool parse(std::string_view word, const E (&all)[N], E* out) {
  for (E e : all) {
    if (word == to_string(e)) {
      *out = e;
      return true;
    }
  }
  return false;
}
}  // namespace

bool from_string(std::string_view word, LossKind* out) {
  constexpr LossKind all[] = {LossKind::kNone, LossKind::kHuber, LossKind::kCauchy};
  return parse(word, all, out);
}

bool from_string(std::string_view word, ResidualKind* out) {
  constexpr ResidualKind all[] = {ResidualKind::kAbsolute, ResidualKind::kRelative, ResidualKind::kLog};
  return parse(word, all, out);
}

bool from_string(std::string_view word, CiMethod* out) {
  constexpr CiMethod all[] = {CiMethod::kJackknifeT, CiMethod::kBootstrapT, CiMethod::kCovariance, CiMethod::kFixed};
  return parse(word, all, out);
}

bool from_string(std::string_view word, CollapseForm* out) { return parse(word, kAllCollapseForms, out); }

}  // namespace rodflow::fit
