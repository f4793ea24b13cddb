// The numbers of a dump's ATOMS rows, field by field (parse_rows, dump_rows.cpp): a decimal
// by Clinger's fast path when it has one (the correctly rounded value, as from_chars gives),
// from_chars or strtod otherwise, and integers that cannot overflow. Header only: the row loop
// calls them for every field of every frame.
#pragma once
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace rodflow::io::dump_fields {

inline bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Clinger's fast path: a decimal with at most 18 digits whose mantissa m <= 2^53 and whose
// power of ten |e| <= 22 is m * 10^e or m / 10^-e with both operands exact doubles, so one
// correctly rounded operation gives the correctly rounded value (the same as from_chars).
// Every %g field of a dump takes this path; anything else returns false.
inline bool parse_decimal_fast(const char* s, const char* q, double& value) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  bool negative = false;
  if (s < q && (*s == '-' || *s == '+')) negative = *s++ == '-';
  std::uint64_t mantissa = 0;
  int digits = 0, exponent = 0;
  for (; s < q && static_cast<unsigned>(*s - '0') < 10; ++s, ++digits) mantissa = 10 * mantissa + (*s - '0');
  if (s < q && *s == '.')
    for (++s; s < q && static_cast<unsigned>(*s - '0') < 10; ++s, ++digits, --exponent)
      mantissa = 10 * mantissa + (*s - '0');
  if (digits == 0 || digits > 18) return false;
  if (s < q && (*s == 'e' || *s == 'E')) {
    ++s;
    bool negative_exponent = false;
    if (s < q && (*s == '-' || *s == '+')) negative_exponent = *s++ == '-';
    int e = 0, e_digits = 0;
    for (; s < q && static_cast<unsigned>(*s - '0') < 10 && e_digits < 4; ++s, ++e_digits) e = 10 * e + (*s - '0');
    if (e_digits == 0) return false;
    exponent += negative_exponent ? -e : e;
  }
  if (s != q || mantissa > (std::uint64_t{1} << 53) || exponent < -22 || exponent > 22) return false;
  const double m = static_cast<double>(mantissa);
  value = exponent < 0 ? m / kPow10[-exponent] : m * kPow10[exponent];
  if (negative) value = -value;
  return true;
}

// Parses a whole field as a double; false when it is not a number. Subnormal or overflowing
// values (from_chars reports them as out of range) go through strtod.
inline bool parse_double(const char* p, const char* q, double& value) {
  if (parse_decimal_fast(p, q, value)) return true;
  const auto r = std::from_chars(p, q, value);
  if (r.ec == std::errc() && r.ptr == q) return true;
  if (r.ec == std::errc::result_out_of_range && r.ptr == q) {
    value = std::strtod(std::string(p, q).c_str(), nullptr);
    return true;
  }
  return false;
}

template <typename Int>
inline bool parse_int(const char* p, const char* q, Int& value) {
  const auto r = std::from_chars(p, q, value);
  return r.ec == std::errc() && r.ptr == q;
}

inline bool is_digit(char c) { return static_cast<unsigned>(c - '0') < 10; }

// The fused fast paths of parse_rows: a field parsed as it is scanned, ending at a blank or at
// e. They return the end of the field, or nullptr for a field they do not take (the general
// path then parses it, with its messages). A decimal takes Clinger's fast path exactly as
// parse_decimal_fast does (the same correctly rounded value); an integer has at most 9 digits
// (int32) or 18 (int64), so that it cannot overflow. The row's end e is a sentinel: *e is the
// row's '\n' or '\r', or the NUL after the text's last character, none of which continues a
// number, so that the character loops need no bound.
inline const char* scan_decimal(const char* p, const char* e, double& value) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  bool negative = false;
  if (*p == '-' || *p == '+') negative = *p++ == '-';
  std::uint64_t mantissa = 0;
  const char* start = p;
  while (is_digit(*p)) mantissa = 10 * mantissa + static_cast<unsigned>(*p++ - '0');
  std::ptrdiff_t digits = p - start;
  int exponent = 0;
  if (*p == '.') {
    const char* fraction = ++p;
    while (is_digit(*p)) mantissa = 10 * mantissa + static_cast<unsigned>(*p++ - '0');
    digits += p - fraction;
    exponent = -static_cast<int>(p - fraction);
  }
  if (digits == 0 || digits > 18) return nullptr;
  if (*p == 'e' || *p == 'E') {
    ++p;
    bool negative_exponent = false;
    if (*p == '-' || *p == '+') negative_exponent = *p++ == '-';
    int x = 0, x_digits = 0;
    for (; is_digit(*p) && x_digits < 4; ++p, ++x_digits) x = 10 * x + (*p - '0');
    if (x_digits == 0) return nullptr;
    exponent += negative_exponent ? -x : x;
  }
  if ((p != e && !is_blank(*p)) || mantissa > (std::uint64_t{1} << 53) || exponent < -22 || exponent > 22)
    return nullptr;
  const double m = static_cast<double>(mantissa);
  value = exponent < 0 ? m / kPow10[-exponent] : m * kPow10[exponent];
  if (negative) value = -value;
  return p;
}

template <typename Int>
inline const char* scan_int(const char* p, const char* e, Int& value) {
  constexpr std::ptrdiff_t kMaxDigits = sizeof(Int) >= 8 ? 18 : 9;
  const bool negative = *p == '-';
  if (negative) ++p;
  const char* start = p;
  std::int64_t v = 0;
  while (is_digit(*p)) v = 10 * v + (*p++ - '0');
  if (p == start || p - start > kMaxDigits || (p != e && !is_blank(*p))) return nullptr;
  value = static_cast<Int>(negative ? -v : v);
  return p;
}

}  // namespace rodflow::io::dump_fields
