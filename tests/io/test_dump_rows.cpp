// parse_rows: the vector row parser (RowParser::kAuto on a CPU with AVX-512 VBMI2) and the
// portable one give the same frame bit for bit and the same messages, for rows of every kind a
// dump may hold: %g and %e numbers, signs, long fields, tabs, "\r\n", long rows, bad fields, a
// last row cut short, rows that end at the end of the text.
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "io/dump_fixtures.h"
#include "rodflow/common/error.h"
#include "rodflow/io/dump_reader.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

const char* kHeader =
    "ITEM: TIMESTEP\n"
    "7\n"
    "ITEM: NUMBER OF ATOMS\n"
    "%N%\n"
    "ITEM: BOX BOUNDS pp ff ff\n"
    "0 21\n"
    "0 10\n"
    "-1 22\n"
    "ITEM: ATOMS id type mol x y z ix vx vy vz omegax omegay omegaz fx fy fz radius mass\n";

std::string header(std::size_t atoms) {
  std::string h = kHeader;
  h.replace(h.find("%N%"), 3, std::to_string(atoms));
  return h;
}

// The first frame of the file, parsed by `parser`: the frame, and the truncation warning or the
// DataError's message from the file name on (also the reader's, for a file too short for its rows).
struct Parsed {
  DumpFrame frame;
  std::string outcome;
};

Parsed parse(const std::filesystem::path& file, RowParser parser, DumpFields fields) {
  Parsed p;
  try {
    DumpReader reader(file, nullptr);
    FrameRows rows;
    if (!reader.next_rows(p.frame, rows)) return {p.frame, "no frame"};
    p.outcome = parse_rows(rows, p.frame, fields, parser);
  } catch (const DataError& e) {
    p.outcome = e.what();
    p.outcome = p.outcome.substr(p.outcome.find(file.filename().string()));
  }
  return p;
}

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Parses text both ways (every column, and bodies only) and expects the same outcome and arrays.
// Returns the outcome with every column ("" when the frame read fine).
std::string expect_same(const std::string& text, const std::string& what) {
  test::TempDir dir;
  test::write_file(dir / "rows.txt", text);
  std::string outcome;
  for (DumpFields fields : {DumpFields::kBodies, DumpFields::kAll}) {
    const Parsed vector = parse(dir / "rows.txt", RowParser::kAuto, fields);
    const Parsed portable = parse(dir / "rows.txt", RowParser::kPortable, fields);
    EXPECT_EQ(vector.outcome, portable.outcome) << what;
    const DumpFrame& a = vector.frame;
    const DumpFrame& b = portable.frame;
    EXPECT_TRUE(same_bits(a.id, b.id) && same_bits(a.type, b.type) && same_bits(a.mol, b.mol) &&
                same_bits(a.image, b.image))
        << what;
    EXPECT_TRUE(same_bits(a.x, b.x) && same_bits(a.v, b.v) && same_bits(a.omega, b.omega)) << what;
    EXPECT_TRUE(same_bits(a.f, b.f) && same_bits(a.radius, b.radius) && same_bits(a.mass, b.mass)) << what;
    outcome = vector.outcome;
  }
  return outcome;
}

// One row of the 18-column layout with these fields.
std::string row(const std::vector<std::string>& fields) {
  std::string r;
  for (const auto& f : fields) r += f + " ";
  r.back() = '\n';
  return r;
}

TEST(DumpRows, VectorRowParserIsUsedOnThisMachine) {
  // The equality tests below only test something where the vector parser runs; say so if not.
  if (!vector_rows_available()) GTEST_SKIP() << "no AVX-512 VBMI2 on this CPU: the portable parser only";
  SUCCEED();
}

TEST(DumpRows, RandomNumbersInEveryFormatParseTheSameBothWays) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> power(-8, 4);
  const char* formats[] = {"%g", "%g", "%g", "%.10g", "%e", "%.3f", "%.17g", "%+g"};
  char buf[64];
  const std::size_t atoms = 3000;
  std::string text = header(atoms);
  for (std::size_t i = 0; i < atoms; ++i) {
    std::vector<std::string> fields = {std::to_string(i + 1), "1", std::to_string(i / 3 + 1)};
    for (int c = 0; c < 15; ++c) {
      // One format per row: a row of %g fields is the vector parser's, one with an exponent or a
      // '+' the portable parser's.
      std::snprintf(buf, sizeof buf, formats[i % 8], mantissa(rng) * std::pow(10.0, power(rng)));
      fields.push_back(c == 3 ? std::to_string(static_cast<int>(i % 5) - 2) : buf);  // ix
    }
    text += row(fields);
  }
  EXPECT_EQ(expect_same(text, "random fields"), "");
}

TEST(DumpRows, ScaledCoordinatesParseTheSameBothWays) {
  // xs ys zs: x = lo + (hi - lo) xs, rounded twice (the vector parser must not fuse it into one
  // multiply-add where the CPU has FMA).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t atoms = 2000;
  std::string text = "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n" + std::to_string(atoms) +
                     "\nITEM: BOX BOUNDS pp ff ff\n-0.37 20.63\n0.1 10.3\n-1.3 22.7\nITEM: ATOMS id type xs ys zs\n";
  char buf[128];
  for (std::size_t i = 0; i < atoms; ++i) {
    std::snprintf(buf, sizeof buf, "%zu 1 %g %g %g\n", i + 1, unit(rng), unit(rng), unit(rng));
    text += buf;
  }
  EXPECT_EQ(expect_same(text, "scaled coordinates"), "");
}

TEST(DumpRows, UnusualButValidRowsParseTheSameBothWays) {
  const std::vector<std::string> plain = {"1", "1", "1", "0.5", "1.25", "-3", "0", "0.1", "-0.2", "0.3",
                                          "1", "2", "3", "4", "5", "6", "0.5", "2.37624"};
  auto with = [&](std::size_t column, const std::string& value) {
    std::vector<std::string> f = plain;
    f[column] = value;
    return row(f);
  };
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"plain", row(plain)},
      {"exponent", with(3, "1.5e-05")},
      {"capital exponent", with(4, "2E+3")},
      {"plus sign", with(5, "+4.5")},
      {"no digits after the point", with(7, "5.")},
      {"no digits before the point", with(8, ".5")},
      {"minus zero", with(9, "-0")},
      {"minus point", with(9, "-.25")},
      {"15-character field", with(10, "0.1234567890123")},
      {"16-character field", with(10, "0.12345678901234")},
      {"17 significant digits", with(10, "0.12345678901234567")},
      {"9-digit type", with(1, "123456789")},
      {"10-digit type", with(1, "1234567890")},
      {"15-digit id", with(0, "123456789012345")},
      {"negative image", with(6, "-12")},
      {"leading zeros", with(3, "007.50")},
      {"tabs between fields", "1\t1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\n"},
      {"several blanks", "  1  1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5   2.37624   \n"},
      {"crlf", "1 1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\r\n"},
      {"row of 300 characters", with(17, std::string(200, '0') + "2.5")},
  };
  for (const auto& [what, r] : rows) EXPECT_EQ(expect_same(header(1) + r, what), "") << what;
  // All of them in one frame, the plain row between them.
  std::string all;
  for (const auto& [what, r] : rows) all += r + row(plain);
  EXPECT_EQ(expect_same(header(2 * rows.size()) + all, "every kind in one frame"), "");
}

TEST(DumpRows, BadRowsGiveTheSameMessagesBothWays) {
  const std::string good = "1 1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\n";
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"letters", "1 1 1 abc 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\n"},
      {"two points", "1 1 1 0.5.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\n"},
      {"lone minus", "1 1 1 - 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\n"},
      {"decimal id", "1.5 1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\n"},
      {"nan", "1 1 1 nan 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\n"},
      {"too few fields", "1 1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5\n"},
      {"too many fields", "1 1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624 9\n"},
      {"a NUL inside", std::string("1 1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.3\0" "7624\n", 57)},
      {"bad force (skipped with bodies only)", "1 1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 x 5 6 0.5 2.37624\n"},
      {"ITEM line in the rows", "ITEM: TIMESTEP\n"},
  };
  for (const auto& [what, r] : rows) {
    expect_same(header(3) + good + r + good, what);
    test::TempDir dir;
    test::write_file(dir / "rows.txt", header(3) + good + r + good);
    EXPECT_NE(parse(dir / "rows.txt", RowParser::kAuto, DumpFields::kAll).outcome, "") << what;  // an error
  }
}

TEST(DumpRows, AnItemLineThatReadsAsARowIsStillAnError) {
  // With an unknown first column (stepped over), "ITEM: 2 1 0.5 0.5 0.5" has the layout's fields.
  const std::string text =
      "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS c_extra id type x y z\n9 1 1 0.5 0.5 0.5\nITEM: 2 1 0.5 0.5 0.5\n";
  expect_same(text, "ITEM line");
  test::TempDir dir;
  test::write_file(dir / "rows.txt", text);
  EXPECT_EQ(parse(dir / "rows.txt", RowParser::kAuto, DumpFields::kAll).outcome,
            "rows.txt:11: atom count disagrees with the rows: NUMBER OF ATOMS is 2 but the ATOMS block has 1 rows");
}

TEST(DumpRows, RowsAtTheEndOfTheTextParseTheSameBothWays) {
  // The vector parser reads the text's last bytes under a mask: rows ending exactly at the end,
  // a last row without its newline (the file cut there), a frame shorter than its atom count.
  const std::string good = "1 1 1 0.5 1.25 -3 0 0.1 -0.2 0.3 1 2 3 4 5 6 0.5 2.37624\n";
  EXPECT_EQ(expect_same(header(1) + good, "one row ending at the end"), "");
  expect_same(header(2) + good + good.substr(0, good.size() - 1), "last row without its newline");
  expect_same(header(2) + good + good.substr(0, 20), "last row cut short");
  expect_same(header(3) + good + good, "frame shorter than its atom count");
  for (std::size_t cut = 1; cut < good.size(); cut += 7)
    expect_same(header(2) + good + good.substr(0, cut), "cut after " + std::to_string(cut));
}

}  // namespace
}  // namespace rodflow::io
