// Enums of the fit module and their one pair of string conversions (the only place where the
// command line's words meet the library's enums; see /work/shared/STYLE.md item 3).
//
//   OrderParameter  which nematic order parameter S enters alpha = 1 - S^b (paper Eq. 2):
//                   planar | director3d | qtensor (DESIGN.md §3; the paper's Eq. 1 is ambiguous).
//   LossKind        robust loss on the normalised residuals: none | huber | cauchy.
//   ResidualKind    absolute | relative | log (see collapse_fit.h for the three definitions).
#pragma once
#include <array>
#include <string>
#include <string_view>

namespace rodflow::fit {

enum class OrderParameter { kPlanar = 0, kDirector3d = 1, kQtensor = 2 };
inline constexpr std::array<OrderParameter, 3> kAllOrderParameters = {
    OrderParameter::kPlanar, OrderParameter::kDirector3d, OrderParameter::kQtensor};

enum class LossKind { kNone, kHuber, kCauchy };
enum class ResidualKind { kAbsolute, kRelative, kLog };

const char* to_string(OrderParameter p);
const char* to_string(LossKind l);
const char* to_string(ResidualKind r);

// Parse a word; return false (leaving *out untouched) when the word is not one of the names.
bool from_string(std::string_view word, OrderParameter* out);
bool from_string(std::string_view word, LossKind* out);
bool from_string(std::string_view word, ResidualKind* out);

}  // namespace rodflow::fit
