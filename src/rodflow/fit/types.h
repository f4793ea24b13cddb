// Enums of the fit module and their one pair of string conversions each (the only place where
// the command line's words meet the library's enums).
//
//   OrderParameter  which nematic order parameter S enters alpha = 1 - S^b (paper Eq. 2): the one
//                   enum of analysis/order_parameter.h (planar | director3d | qtensor; the three
//                   definitions in docs/conventions.md).
//   LossKind        robust loss on the normalised residuals: none | huber | cauchy.
//   ResidualKind    absolute | relative | log (see collapse_fit.h for the three definitions).
//   CiMethod        how the error and the 95% interval of b were made, over realisations (runs):
//                   jackknife-t (delete-one-realisation jackknife standard error, Student-t on
//                   realisations - 1 dof) | bootstrap-t (standard deviation of a bootstrap over
//                   realisations, the same t interval) | covariance (b +- 1.96 x the Ceres error,
//                   fewer than two realisations) | fixed (b given, no interval).
//   CollapseForm    the hampering law fitted: power alpha = 1 - S^q (the paper's Eq. 2, q = b) |
//                   complement alpha = (1 - S)^q | linear alpha = 1 - q S.
#pragma once
#include <string_view>

#include "rodflow/analysis/order_parameter.h"

namespace rodflow::fit {

using analysis::kAllOrderParameters;
using analysis::OrderParameter;
using analysis::to_string;
using analysis::from_string;

enum class LossKind { kNone, kHuber, kCauchy };
enum class ResidualKind { kAbsolute, kRelative, kLog };
enum class CiMethod { kJackknifeT, kBootstrapT, kCovariance, kFixed };
enum class CollapseForm { kPower, kComplement, kLinear };
inline constexpr CollapseForm kAllCollapseForms[] = {CollapseForm::kPower, CollapseForm::kComplement,
                                                     CollapseForm::kLinear};

const char* to_string(LossKind l);
const char* to_string(ResidualKind r);
const char* to_string(CiMethod m);
const char* to_string(CollapseForm f);

// Parse a word; return false (leaving *out untouched) when the word is not one of the names.
bool from_string(std::string_view word, LossKind* out);
bool from_string(std::string_view word, ResidualKind* out);
bool from_string(std::string_view word, CiMethod* out);
bool from_string(std::string_view word, CollapseForm* out);

}  // namespace rodflow::fit
