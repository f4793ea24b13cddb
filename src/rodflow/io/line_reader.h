// LineReader: streams the lines of a text file that may be gzip-compressed (a plain file by
// read(2), a .gz one by zlib's gzread), one line at a time, with line numbers for error messages.
// Lines are handed out as string_views into an internal buffer (valid until the next call),
// found with memchr in large blocks: no iostreams, no per-line allocation.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rodflow::io {

// The text take_lines reads into: it grows without filling the new bytes first (the file's bytes
// are read straight into them), and a NUL always follows its last byte (parse_rows's sentinel).
class TextBuffer {
 public:
  const char* data() const { return data_ ? data_.get() : ""; }
  std::size_t size() const { return size_; }
  std::string_view view() const { return {data(), size_}; }
  void clear();
  void append(const char* first, const char* last);
  // n more bytes at the end, not yet written: where they start (valid until the buffer next grows).
  char* grow(std::size_t n);
  // Drops the last n bytes.
  void drop(std::size_t n);

 private:
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;  // bytes, with the NUL's
};

class LineReader {
 public:
  static constexpr std::size_t kDefaultBlock = std::size_t{1} << 20;  // bytes per gzread

  // Opens path; throws DataError ("FILE: cannot open ...") when it cannot be read. block: bytes
  // decompressed per read (small when only the first lines are wanted).
  explicit LineReader(const std::filesystem::path& path, std::size_t block = kDefaultBlock);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // Next line without its '\n' (and without a trailing '\r'). Returns false at end of file.
  // A last line with no final newline is returned too; ended_with_newline() tells it apart.
  // Throws DataError on a read or decompression error.
  bool next(std::string_view& line);
  // Appends the next n lines to out, each with its '\n' as in the file (a '\r' before it kept):
  // what the buffer holds is copied, the rest is read from the file straight into out (no copy
  // through the buffer; the bytes read past the n-th line are moved back to it). Returns the
  // lines taken: fewer than n when the file ends first. A last line with no final newline is
  // taken too (ended_with_newline()).
  std::size_t take_lines(std::size_t n, TextBuffer& out);
  // Number of the line last returned (1-based); 0 before the first.
  std::int64_t line_number() const { return line_number_; }
  // False when the line last returned was cut off by the end of the file (no '\n').
  bool ended_with_newline() const { return last_had_newline_; }
  // Decompressed bytes consumed so far.
  std::uint64_t bytes() const { return bytes_; }
  // An upper bound on the bytes still to be handed out after the line last returned: exact for
  // a plain file; for a gzip file, the compressed bytes left times deflate's largest expansion
  // (kMaxDeflateRatio) plus what zlib may hold decompressed. Used to refuse sizes a file cannot
  // hold before allocating for them. UINT64_MAX when the file's size is unknown (a pipe).
  std::uint64_t remaining_bytes_bound() const;
  const std::string& path() const { return path_; }

  // deflate expands at most 1032:1 (258-byte matches coded in 2 bits: zlib's technical notes).
  static constexpr std::uint64_t kMaxDeflateRatio = 1032;

 private:
  bool refill();
  // gzread into dst; the bytes read (0 at the end of the file). Throws DataError on an error.
  std::size_t read_into(char* dst, std::size_t want);

  std::string path_;
  void* gz_ = nullptr;  // gzFile (kept opaque so that zlib.h stays out of this header)
  int fd_ = -1;         // a plain file's descriptor (then no gz_)
  std::size_t block_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;  // first unread byte in buffer_
  std::size_t end_ = 0;    // one past the last valid byte
  bool eof_ = false;
  bool last_had_newline_ = true;
  std::int64_t line_number_ = 0;
  std::uint64_t bytes_ = 0;
  std::uint64_t file_size_ = UINT64_MAX;  // bytes on disk, UINT64_MAX when unknown
  std::size_t mean_line_ = 0;             // bytes per line of the last take_lines (0: none yet)
  static constexpr std::size_t kReadPastLines = 4096;  // take_lines reads this much more than it expects to need
};

}  // namespace rodflow::io
