// The evidence of the paper's claims (claims.h), compared and written the same way for every
// claim: two measured values differ when |a - b| > kSignificance sqrt(err_a^2 + err_b^2); the
// series of cases a claim runs over (the base parameters of the paper's Table 1 except the one
// the series varies, at the drive velocity most CS cases share); the numbers as text and as
// claim_values rows. Internal to the report module.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "rodflow/report/claims.h"

namespace rodflow::report::evidence {

inline constexpr double kSameParameter = 1e-6;  // scene values are written with 17 digits

// The parameter a series varies (kNone: the base case itself).
enum class Free { kNone, kR, kMuP, kMuW, kLy, kMTilde };

bool same(double a, double b);  // equal scene parameters (both finite, within kSameParameter)
double err0(double e);          // an error, 0 when unknown (not finite)
// a - b in units of the combined error (0 when the errors are both 0 and the values equal).
double z_difference(const Measured& a, const Measured& b);
bool greater(const Measured& a, const Measured& b);  // a > b beyond kSignificance
bool differ(const Measured& a, const Measured& b);
bool known(const Measured& m);  // measured in at least one realisation, finite

std::string fmt(double v, int digits = 3);
std::string fmt(const Measured& m);      // "0.560 ± 0.017", "(1 run)", or "–"
std::string fmt(const ExponentFit& f);   // b with its CI and runs, or why the fit failed

// The drive velocity of the series: the V~ most CS cases share (the paper's base is 1; a reduced
// campaign may drive faster to reach the strain thresholds sooner). Ties: the smaller V~.
double series_drive(const std::vector<ClaimGroup>& groups);
// A CS case at the base parameters (at the series' drive velocity) except the one left free.
bool base_except(const ClaimGroup& g, Free free, double drive);
// The base CS case at the same R as g (nullptr: none).
const ClaimGroup* base_of(const std::vector<ClaimGroup>& groups, const ClaimGroup& g, double drive);
// Groups passing `keep`, sorted by `key` (ties: first seen).
std::vector<const ClaimGroup*> series(const std::vector<ClaimGroup>& groups,
                                      const std::function<bool(const ClaimGroup&)>& keep,
                                      const std::function<double(const ClaimGroup&)>& key);
// The series' groups whose value v is known.
std::vector<const ClaimGroup*> with(std::vector<const ClaimGroup*> s,
                                    const std::function<const Measured&(const ClaimGroup&)>& v);
// No step of the series decreases beyond kSignificance (for increasing = true), and the last
// value exceeds the first beyond it.
bool monotonic(const std::vector<const ClaimGroup*>& s, const std::function<const Measured&(const ClaimGroup&)>& v,
               bool increasing);

// One claim_values row: a case's measured value, or a fitted exponent of a subject.
ClaimValue value_of(const std::string& quantity, const ClaimGroup& g, const std::string& parameter, double parameter_value,
                    const Measured& m);
ClaimValue value_of(const std::string& quantity, const std::string& subject, const ExponentFit& f);
// "R 1.5: 0.560 ± 0.017; R 1.8: ..." and each number into *values (quantity: its name there).
std::string listing(const std::vector<const ClaimGroup*>& s, const std::string& key_name,
                    const std::function<double(const ClaimGroup&)>& key,
                    const std::function<const Measured&(const ClaimGroup&)>& value, const std::string& quantity,
                    std::vector<ClaimValue>* values);

ClaimResult untested(int n, std::string claim, std::string why, std::vector<ClaimValue> values = {});
Verdict verdict(bool pass);

const Measured& S_of(const ClaimGroup& g);
const Measured& phi_of(const ClaimGroup& g);
const Measured& theta_of(const ClaimGroup& g);
const Measured& k_of(const ClaimGroup& g);
double R_of(const ClaimGroup& g);

}  // namespace rodflow::report::evidence
