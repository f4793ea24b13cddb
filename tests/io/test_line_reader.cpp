// LineReader: the same lines from plain and gzip files, line numbers, CRLF, a last line with
// no newline, lines longer than the read block, take_lines as next() line by line (also between header lines), and clear
// errors for unreadable input.
#include "rodflow/io/line_reader.h"

#include "io/dump_fixtures.h"
#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

std::vector<std::string> all_lines(const std::filesystem::path& p, std::size_t block = LineReader::kDefaultBlock) {
  LineReader r(p, block);
  std::vector<std::string> out;
  std::string_view line;
  while (r.next(line)) out.emplace_back(line);
  return out;
}

TEST(LineReader, PlainAndGzipGiveTheSameLines) {
  test::TempDir dir;
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "line " + std::to_string(i) + " " + std::string(i % 50, 'x') + "\n";
  test::write_file(dir / "a.txt", text);
  test::write_gz(dir / "a.txt.gz", text);
  const auto plain = all_lines(dir / "a.txt", 4096);  // many refills
  const auto gz = all_lines(dir / "a.txt.gz");
  ASSERT_EQ(plain.size(), 20000u);
  EXPECT_EQ(plain, gz);
  EXPECT_EQ(plain[12345], "line 12345 " + std::string(12345 % 50, 'x'));
  LineReader r(dir / "a.txt.gz");
  std::string_view line;
  while (r.next(line)) {
  }
  EXPECT_EQ(r.bytes(), text.size());
  EXPECT_EQ(r.line_number(), 20000);
}

TEST(LineReader, CrLfLastLineWithoutNewlineAndLongLines) {
  test::TempDir dir;
  const std::string longline(20000, 'y');
  test::write_file(dir / "b.txt", "one\r\n\ntwo\n" + longline + "\nlast");
  LineReader r(dir / "b.txt", 4096);
  std::string_view line;
  ASSERT_TRUE(r.next(line));
  EXPECT_EQ(line, "one");
  ASSERT_TRUE(r.next(line));
  EXPECT_EQ(line, "");
  ASSERT_TRUE(r.next(line));
  EXPECT_EQ(line, "two");
  EXPECT_TRUE(r.ended_with_newline());
  ASSERT_TRUE(r.next(line));
  EXPECT_EQ(line, longline);
  ASSERT_TRUE(r.next(line));
  EXPECT_EQ(line, "last");
  EXPECT_FALSE(r.ended_with_newline());
  EXPECT_EQ(r.line_number(), 5);
  EXPECT_FALSE(r.next(line));
}

// take_lines counts the newlines 64 bytes at a time: runs of n lines that end anywhere in a block,
// blocks with no newline, lines cut by a refill, and a last line without a newline must give the
// same text and counts as next() line by line.
TEST(LineReader, TakeLinesAsNextLineByLine) {
  test::TempDir dir;
  std::string text;
  for (int i = 0; i < 5000; ++i) text += std::to_string(i) + std::string((i * 37) % 150, 'x') + (i % 7 ? "\n" : "\r\n");
  for (bool final_newline : {true, false}) {
    const std::string body = final_newline ? text : text + "tail without newline";
    test::write_file(dir / "t.txt", body);
    const auto expected = all_lines(dir / "t.txt");
    for (std::size_t n : {std::size_t{1}, std::size_t{3}, std::size_t{64}, std::size_t{1000}, std::size_t{7000}}) {
      LineReader r(dir / "t.txt", 4096);  // many refills, lines cut at block ends
      std::string all;
      std::size_t lines = 0;
      bool last_cut = false;  // the call that took the last line said it had no newline
      for (;;) {
        TextBuffer chunk;
        const std::size_t got = r.take_lines(n, chunk);
        EXPECT_EQ(chunk.data()[chunk.size()], '\0');  // parse_rows's sentinel
        all += chunk.view();
        lines += got;
        if (got > 0) last_cut = !r.ended_with_newline();
        if (got < n) break;
      }
      EXPECT_EQ(all, body) << n;
      EXPECT_EQ(lines, expected.size()) << n;
      EXPECT_EQ(r.line_number(), static_cast<std::int64_t>(expected.size())) << n;
      EXPECT_EQ(last_cut, !final_newline) << n;
    }
  }
}

// A dump's pattern: a few header lines by next(), then a frame's rows by take_lines, which reads
// them straight into its buffer and gives back what it read past them. Lines of varying length,
// plain and gzip, a 4 kB block and the default one: the same lines as next() line by line.
TEST(LineReader, TakeLinesBetweenHeaderLinesAsNextLineByLine) {
  test::TempDir dir;
  std::string text;
  const std::size_t frames = 40, header = 3;
  std::vector<std::size_t> rows;
  for (std::size_t f = 0; f < frames; ++f) {
    rows.push_back(50 + (f * 131) % 900);
    text += "ITEM: FRAME " + std::to_string(f) + "\nA\nB\n";
    for (std::size_t i = 0; i < rows.back(); ++i) text += std::to_string(i) + std::string((i * 13 + f) % 90, 'y') + "\n";
  }
  test::write_file(dir / "t.txt", text);
  test::write_gz(dir / "t.txt.gz", text);
  for (const char* name : {"t.txt", "t.txt.gz"}) {
    for (std::size_t block : {std::size_t{4096}, LineReader::kDefaultBlock}) {
      const auto expected = all_lines(dir / name);
      LineReader r(dir / name, block);
      std::size_t line = 0;
      for (std::size_t f = 0; f < frames; ++f) {
        std::string_view l;
        for (std::size_t h = 0; h < header; ++h) {
          ASSERT_TRUE(r.next(l)) << name;
          EXPECT_EQ(l, expected[line++]) << name;
        }
        TextBuffer chunk;
        ASSERT_EQ(r.take_lines(rows[f], chunk), rows[f]) << name;
        std::string joined;
        for (std::size_t i = 0; i < rows[f]; ++i) joined += expected[line++] + "\n";
        EXPECT_EQ(chunk.view(), joined) << name << " frame " << f;
        EXPECT_EQ(r.line_number(), static_cast<std::int64_t>(line)) << name;
      }
      std::string_view l;
      EXPECT_FALSE(r.next(l)) << name;
      EXPECT_EQ(r.bytes(), text.size()) << name;
    }
  }
}

TEST(LineReader, UnreadableInputThrowsDataError) {
  test::TempDir dir;
  EXPECT_THROW(LineReader(dir / "missing.txt"), DataError);
  EXPECT_THROW(LineReader(dir.path()), DataError);  // a directory
  // A gzip header followed by garbage: a decompression error, not silent data.
  test::write_gz(dir / "ok.gz", std::string(100000, 'a'));
  std::string bad = test::read_file(dir / "ok.gz");
  for (std::size_t i = 20; i < bad.size(); ++i) bad[i] = static_cast<char>(i * 7);
  test::write_file(dir / "bad.gz", bad);
  try {
    all_lines(dir / "bad.gz");
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.gz:1: read error"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rodflow::io
