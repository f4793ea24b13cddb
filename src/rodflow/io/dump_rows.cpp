// parse_rows (dump_reader.h): the rows of one frame, taken as text by DumpReader::next_rows,
// parsed into the frame's arrays by the column layout (dump_columns.h): a row at a time by the
// vector row parser where the CPU has it, else (and for the rows it leaves) field by field by the
// portable one (dump_fields.h). Runs on the import's worker threads: it reads the shared layout only.
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "rodflow/common/error.h"
#include "rodflow/io/dump_columns.h"
#include "rodflow/io/dump_fields.h"
#include "rodflow/io/dump_reader.h"

namespace rodflow::io {

using namespace dump_fields;
using Slot = ColumnSlot;

namespace {

// A number into its column of the frame (scaled coordinates converted with the box).
inline void store_double(DumpFrame& frame, Slot s, std::size_t row, double value, const std::array<double, 3>& scale,
                         const std::array<double, 3>& offset) {
  const int k = static_cast<int>(s);
  if (s <= Slot::kZ) {
    const int a = k - static_cast<int>(Slot::kX);
    frame.x[3 * row + a] = offset[a] + scale[a] * value;
  } else if (s <= Slot::kVz) {
    frame.v[3 * row + (k - static_cast<int>(Slot::kVx))] = value;
  } else if (s <= Slot::kOz) {
    frame.omega[3 * row + (k - static_cast<int>(Slot::kOx))] = value;
  } else if (s <= Slot::kFz) {
    frame.f[3 * row + (k - static_cast<int>(Slot::kFx))] = value;
  } else if (s == Slot::kRadius) {
    frame.radius[row] = value;
  } else {
    frame.mass[row] = value;
  }
}

// Calls f with the frame's integer that slot s of row `row` goes to (id, type, mol or an image
// flag, of their own types). False for a slot that is not an integer's.
template <typename F>
[[gnu::always_inline]] inline bool with_int_slot(DumpFrame& frame, Slot s, std::size_t row, F&& f) {
  switch (s) {
    case Slot::kId:
      f(frame.id[row]);
      return true;
    case Slot::kType:
      f(frame.type[row]);
      return true;
    case Slot::kMol:
      f(frame.mol[row]);
      return true;
    case Slot::kIx:
    case Slot::kIy:
    case Slot::kIz:
      f(frame.image[3 * row + (static_cast<int>(s) - static_cast<int>(Slot::kIx))]);
      return true;
    default:
      return false;
  }
}

// "FILE:LINE: warning: the last frame (...) is truncated (WHAT): dropped".
std::string truncation_warning(const DumpFrame& frame, std::int64_t line, const std::string& what) {
  return frame.file + ":" + std::to_string(line) + ": warning: the last frame (timestep " + std::to_string(frame.step) +
         ", line " + std::to_string(frame.line) + ") is truncated (" + what + "): dropped";
}

// The vector row parser (AVX-512 with VBMI2, chosen at run time): a whole row's field starts
// from its 64-byte blocks at once, then each field [-]digits[.digits] of at most 15 characters
// converted without a branch per character: its digits compressed together, right-aligned and
// summed by multiply-add (up to 15 digits into one integer). The mantissa and the power of ten
// are those of scan_decimal / scan_int, and the value is formed by the same one operation, so
// each number is bit for bit what the portable parser gives. It takes a row only when the row
// is plain (every field of the layout present, ' ' between them, a '\n' at its end, no other
// control character, not "ITEM:") and every parsed field is of that simple kind; any other row
// (an exponent, a '+', a tab or "\r\n", a bad or missing field, the file's last row without its
// newline) goes to the portable parser, which parses it again from its start and gives every
// message. Loads never reach past the text: the last bytes are read under a mask.
#if defined(__x86_64__)
#define RODFLOW_VECTOR_ROWS __attribute__((target("avx512f,avx512bw,avx512vl,avx512vbmi2,bmi,bmi2,popcnt")))

bool vector_rows_supported() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512vbmi2") &&
         __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
}

// One simple field at p, which ends before the text does: its digits as an integer, how many
// follow the point, the sign. False for anything else (the row is then parsed by the portable
// parser).
struct SimpleNumber {
  std::uint64_t mantissa = 0;
  unsigned digits = 0, fraction_digits = 0;
  bool negative = false, has_point = false;
};

// kRightAlignTable.bytes[n]: the shuffle moving bytes 0..n-1 to 16-n..15, zeros before them.
struct RightAlignTable {
  alignas(16) signed char bytes[17][16];
  constexpr RightAlignTable() : bytes() {
    for (int n = 0; n <= 16; ++n)
      for (int i = 0; i < 16; ++i) bytes[n][i] = static_cast<signed char>(i >= 16 - n ? i - (16 - n) : -128);
  }
};
constexpr RightAlignTable kRightAlignTable;

RODFLOW_VECTOR_ROWS inline bool simple_number(const char* p, const char* text_end, SimpleNumber& n) {
  const std::ptrdiff_t left = text_end - p;
  const __m128i v = left >= 16 ? _mm_loadu_si128(reinterpret_cast<const __m128i*>(p))
                               : _mm_maskz_loadu_epi8(static_cast<__mmask16>(_bzhi_u32(0xFFFFu, static_cast<unsigned>(left))), p);
  const unsigned ends = _mm_cmple_epu8_mask(v, _mm_set1_epi8(' '));  // ' ', '\n' or past the text
  const unsigned length = _tzcnt_u32(ends | 0x10000u);
  const unsigned field = (1u << length) - 1u;
  const __m128i values = _mm_sub_epi8(v, _mm_set1_epi8('0'));
  const unsigned digit = _mm_cmple_epu8_mask(values, _mm_set1_epi8(9)) & field;
  const unsigned point = _mm_cmpeq_epi8_mask(v, _mm_set1_epi8('.')) & field;
  const unsigned minus = *p == '-' ? 1u : 0u;
  n.digits = static_cast<unsigned>(_mm_popcnt_u32(digit));
  if (length == 16 || (digit | point | minus) != field || (point & (point - 1u)) || n.digits == 0) return false;
  // The digits packed, then moved to the top of the register: the last one in byte 15.
  const __m128i packed = _mm_maskz_compress_epi8(static_cast<__mmask16>(digit), values);
  const __m128i right =
      _mm_shuffle_epi8(packed, _mm_load_si128(reinterpret_cast<const __m128i*>(kRightAlignTable.bytes[n.digits])));
  const __m128i pairs = _mm_maddubs_epi16(right, _mm_set_epi8(1, 10, 1, 10, 1, 10, 1, 10, 1, 10, 1, 10, 1, 10, 1, 10));
  const __m128i fours = _mm_madd_epi16(pairs, _mm_set_epi16(1, 100, 1, 100, 1, 100, 1, 100));
  const __m128i fours16 = _mm_packus_epi32(fours, fours);
  const __m128i eights = _mm_madd_epi16(fours16, _mm_set_epi16(1, 10000, 1, 10000, 1, 10000, 1, 10000));
  const std::uint64_t high = static_cast<std::uint32_t>(_mm_cvtsi128_si32(eights));
  const std::uint64_t low = static_cast<std::uint32_t>(_mm_extract_epi32(eights, 1));
  n.mantissa = high * 100000000u + low;
  n.fraction_digits = static_cast<unsigned>(_mm_popcnt_u32(digit & (0u - (point << 1))));
  n.negative = minus != 0;
  n.has_point = point != 0;
  return true;
}

template <typename Int>
RODFLOW_VECTOR_ROWS inline bool simple_int(const char* p, const char* text_end, Int& value) {
  SimpleNumber n;
  if (!simple_number(p, text_end, n) || n.has_point || n.digits > (sizeof(Int) >= 8 ? 18u : 9u)) return false;
  const auto m = static_cast<std::int64_t>(n.mantissa);
  value = static_cast<Int>(n.negative ? -m : m);
  return true;
}

// Parses the row at row into the frame's row r. Returns the start of the next row, or nullptr
// when it leaves the row to the portable parser (fields already stored are then stored again).
RODFLOW_VECTOR_ROWS const char* vector_row(const char* row, const char* text_end, const Slot* slots, std::size_t ncol,
                                           DumpFrame& frame, std::size_t r, const std::array<double, 3>& scale,
                                           const std::array<double, 3>& offset) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  constexpr int kBlocks = 4;  // rows of up to 256 characters
  if (row >= text_end || *row == 'I') return nullptr;  // "ITEM:": the portable parser's message
  std::uint64_t starts[kBlocks];
  std::uint64_t carry = 1;  // the row's first character starts a field unless it is a blank
  int blocks = 0;
  const char* newline = nullptr;
  std::size_t fields = 0;
  for (; blocks < kBlocks; ++blocks) {
    const char* b = row + 64 * blocks;
    if (b >= text_end) return nullptr;
    const std::ptrdiff_t left = text_end - b;
    const __m512i v = left >= 64 ? _mm512_loadu_si512(b) : _mm512_maskz_loadu_epi8(_bzhi_u64(~0ull, static_cast<unsigned>(left)), b);
    const std::uint64_t nl = _mm512_cmpeq_epi8_mask(v, _mm512_set1_epi8('\n'));
    const std::uint64_t control = _mm512_cmplt_epu8_mask(v, _mm512_set1_epi8(' '));
    const std::uint64_t before = nl ? _blsmsk_u64(nl) >> 1 : ~0ull;  // the row's characters in this block
    if (control & before) return nullptr;  // a tab, '\r', NUL or the text's end inside the row
    const std::uint64_t blank = _mm512_cmpeq_epi8_mask(v, _mm512_set1_epi8(' ')) | control;
    starts[blocks] = ~blank & ((blank << 1) | carry) & before;
    fields += static_cast<std::size_t>(_mm_popcnt_u64(starts[blocks]));
    carry = blank >> 63;
    if (nl) {
      newline = b + _tzcnt_u64(nl);
      ++blocks;
      break;
    }
  }
  if (!newline || fields != ncol) return nullptr;
  int block = 0;
  std::uint64_t left_in_block = starts[0];
  for (std::size_t col = 0; col < ncol; ++col) {
    while (!left_in_block) left_in_block = starts[++block];
    const char* p = row + 64 * block + _tzcnt_u64(left_in_block);
    left_in_block = _blsr_u64(left_in_block);
    const Slot s = slots[col];
    bool ok = true;
    if (s != Slot::kSkip &&
        !with_int_slot(frame, s, r, [&](auto& v) RODFLOW_VECTOR_ROWS { ok = simple_int(p, text_end, v); })) {
      SimpleNumber n;
      ok = simple_number(p, text_end, n);
      if (ok) {  // as scan_decimal: m / 10^k (m / 1 = m * 1 = m without a fraction), the sign
        // flipped; without a branch on either, which vary from field to field
        static constexpr double kSign[2] = {1.0, -1.0};  // x * -1 is -x exactly, -0 for 0
        const double value = static_cast<double>(n.mantissa) / kPow10[n.fraction_digits] * kSign[n.negative];
        store_double(frame, s, r, value, scale, offset);
      }
    }
    if (!ok) return nullptr;
  }
  return newline + 1;
}
#else
bool vector_rows_supported() { return false; }
const char* vector_row(const char*, const char*, const Slot*, std::size_t, DumpFrame&, std::size_t,
                       const std::array<double, 3>&, const std::array<double, 3>&) {
  return nullptr;
}
#endif

// The portable parser's row: the characters p..e (without the '\n'), field by field.
// Returns a truncation warning when the frame's last row is cut short, else "".
std::string portable_row(const char* p, const char* e, bool cut, const DumpColumns& c, const Slot* slots,
                         DumpFrame& frame, std::size_t row, std::int64_t line_number,
                         const std::array<double, 3>& scale, const std::array<double, 3>& offset) {
  const std::size_t ncol = c.slots.size();
  const std::size_t n = frame.id.size();
  auto fail = [&](const std::string& what) {
    throw DataError(frame.file + ":" + std::to_string(line_number) + ": " + what);
  };
  if (std::string_view(p, static_cast<std::size_t>(e - p)).starts_with("ITEM:"))
    fail("atom count disagrees with the rows: NUMBER OF ATOMS is " + std::to_string(n) + " but the ATOMS block has " +
         std::to_string(row) + " rows");
  for (std::size_t col = 0; col < ncol; ++col) {
    while (p < e && is_blank(*p)) ++p;
    if (p == e) {
      if (cut) return truncation_warning(frame, line_number, "the last row is cut short");
      fail("row has " + std::to_string(col) + " fields, the ATOMS header names " + std::to_string(ncol));
    }
    const Slot s = slots[col];
    double value = 0.0;
    const char* fast = nullptr;
    if (s != Slot::kSkip && !with_int_slot(frame, s, row, [&](auto& v) { fast = scan_int(p, e, v); })) {
      fast = scan_decimal(p, e, value);
      if (fast) store_double(frame, s, row, value, scale, offset);
    }
    if (fast) {
      p = fast;
      continue;
    }
    const char* q = p;
    while (q < e && !is_blank(*q)) ++q;
    bool ok = true;
    if (s != Slot::kSkip && !with_int_slot(frame, s, row, [&](auto& v) { ok = parse_int(p, q, v); })) {
      ok = parse_double(p, q, value);
      if (ok && !std::isfinite(value))
        fail("field " + std::to_string(col + 1) + " (" + c.labels[col] + ") is " + std::string(p, q) +
             ": not a finite number");
      store_double(frame, s, row, value, scale, offset);
    }
    if (!ok) {
      if (q == e && cut) return truncation_warning(frame, line_number, "the last row is cut short");
      fail("field " + std::to_string(col + 1) + " (" + c.labels[col] + ") '" + std::string(p, q).substr(0, 40) +
           "' is not a number of the expected kind");
    }
    p = q;
  }
  while (p < e && is_blank(*p)) ++p;
  if (p != e) fail("row has more fields than the " + std::to_string(ncol) + " the ATOMS header names");
  return "";
}

}  // namespace

bool vector_rows_available() {
  static const bool available = vector_rows_supported();
  return available;
}

std::string parse_rows(const FrameRows& rows, DumpFrame& frame, DumpFields fields, RowParser parser) {
  const bool vector = parser == RowParser::kAuto && vector_rows_available();
  const DumpColumns& c = *rows.columns;
  const std::size_t ncol = c.slots.size();
  const bool bodies = fields == DumpFields::kBodies;
  const Slot* slots = bodies ? c.body_slots.data() : c.slots.data();
  if (bodies) frame.has_force = frame.has_radius = frame.has_mass = false;
  const std::size_t n = frame.id.size();
  std::array<double, 3> scale{}, offset{};
  for (int a = 0; a < 3; ++a) {
    scale[a] = c.scaled[a] ? frame.hi[a] - frame.lo[a] : 1.0;
    offset[a] = c.scaled[a] ? frame.lo[a] : 0.0;
  }
  const char* text = rows.text.data();
  const char* text_end = text + rows.text.size();
  std::int64_t line_number = frame.atoms_line;
  for (std::size_t row = 0; row < rows.lines; ++row) {
    ++line_number;
    if (vector) {
      if (const char* next = vector_row(text, text_end, slots, ncol, frame, row, scale, offset)) {
        text = next;
        continue;
      }
    }
    const char* p = text;
    const char* nl = static_cast<const char*>(std::memchr(text, '\n', static_cast<std::size_t>(text_end - text)));
    const char* e = nl ? nl : text_end;
    text = nl ? nl + 1 : text_end;
    if (nl && e > p && e[-1] == '\r') --e;  // as LineReader::next hands out lines
    const bool cut = row + 1 == rows.lines && rows.last_without_newline;  // the file ends inside this row
    std::string truncated = portable_row(p, e, cut, c, slots, frame, row, line_number, scale, offset);
    if (!truncated.empty()) return truncated;
  }
  if (rows.lines < n)
    return truncation_warning(frame, rows.end_line, std::to_string(rows.lines) + " of " + std::to_string(n) + " rows");
  return "";
}

}  // namespace rodflow::io
