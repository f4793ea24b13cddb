#include "rodflow/io/line_reader.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "rodflow/common/error.h"

namespace rodflow::io {
namespace {

// zlib's own input buffer (gzbuffer). gzread copies through zlib's buffers a request smaller than
// twice this, and reads (or inflates) a larger one straight into the caller's memory: 64 kB lets a
// frame's rows (take_lines, ~100 kB and more) go straight from the file into the frame's text.
constexpr unsigned kZlibBuffer = 1u << 16;

gzFile as_gz(void* p) { return static_cast<gzFile>(p); }

// Past the `want`-th '\n' of [p, stop); when there are fewer, past the last one (p when none)
// and `want` lowered by the ones found. 64 bytes at a time: the newlines of a block counted
// from a bit mask and skipped together, instead of one memchr call per line (rows of ~100 bytes).
__attribute__((target_clones("popcnt", "default"))) const char* past_newlines(const char* p, const char* stop,
                                                                            std::size_t& want) {
  const char* after_last = p;
#if defined(__SSE2__)
  const __m128i newline = _mm_set1_epi8('\n');
  while (want > 0 && stop - p >= 64) {
    std::uint64_t mask = 0;
    for (int k = 0; k < 4; ++k) {
      const __m128i block = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * k));
      mask |= static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(block, newline))))
              << (16 * k);
    }
    const std::size_t found = static_cast<std::size_t>(__builtin_popcountll(mask));
    if (found < want) {
      want -= found;
      if (mask) after_last = p + 64 - __builtin_clzll(mask);
      p += 64;
      continue;
    }
    for (std::size_t k = 1; k < want; ++k) mask &= mask - 1;  // drop the newlines before the last wanted
    want = 0;
    return p + __builtin_ctzll(mask) + 1;
  }
#endif
  for (; want > 0; --want) {
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(stop - p));
    if (!nl) return after_last;
    p = after_last = static_cast<const char*>(nl) + 1;
  }
  return p;
}

}  // namespace

LineReader::LineReader(const std::filesystem::path& path, std::size_t block)
    : path_(path.string()), block_(std::max<std::size_t>(block, 4096)) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw DataError(path_ + ": cannot read: is a directory");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && std::filesystem::is_regular_file(path, ec)) {
    file_size_ = size;
    // A small file needs no 1 MB block (zeroing it costs more than reading the file): 64 times
    // its size still takes a plain file, or most gzip files, in one read.
    block_ = std::max<std::size_t>(4096, std::min<std::uint64_t>(block_, 64 * std::max<std::uint64_t>(size, 1)));
  }
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw DataError(path_ + ": cannot open: " + std::strerror(errno));
  // A plain file is read with read(2), straight into the caller's memory; a gzip file (its magic
  // bytes), or anything pread cannot look into (a pipe), through zlib.
  unsigned char magic[2] = {0, 0};
  const ssize_t looked = ::pread(fd, magic, 2, 0);
  if (looked >= 0 && !(looked == 2 && magic[0] == 0x1f && magic[1] == 0x8b)) {
    fd_ = fd;
  } else {
    gzFile f = gzdopen(fd, "rb");
    if (!f) {
      ::close(fd);
      throw DataError(path_ + ": cannot open: " + std::strerror(errno));
    }
    gzbuffer(f, block_ >= kZlibBuffer ? kZlibBuffer : static_cast<unsigned>(block_));
    gz_ = f;
  }
  buffer_.resize(block_);
}

std::uint64_t LineReader::remaining_bytes_bound() const {
  if (file_size_ == UINT64_MAX) return UINT64_MAX;
  const std::uint64_t buffered = end_ - begin_;  // read from the file, not yet handed out
  // gzdirect is 1 for a file that is not gzip (known once the first block was read).
  if (fd_ >= 0 || (bytes_ > 0 && gzdirect(as_gz(gz_)) == 1)) return file_size_ > bytes_ ? file_size_ - bytes_ + buffered : buffered;
  const z_off_t raw = gzoffset(as_gz(gz_));  // compressed bytes taken by zlib so far
  const std::uint64_t left = raw >= 0 && static_cast<std::uint64_t>(raw) < file_size_ ? file_size_ - raw : 0;
  const std::uint64_t held = 2 * std::uint64_t{kZlibBuffer};  // zlib's output buffer is twice its input buffer
  if (left > (UINT64_MAX - held - buffered) / kMaxDeflateRatio) return UINT64_MAX;
  return left * kMaxDeflateRatio + held + buffered;
}

LineReader::~LineReader() {
  if (gz_) gzclose(as_gz(gz_));
  if (fd_ >= 0) ::close(fd_);
}

std::size_t LineReader::read_into(char* dst, std::size_t want) {
  if (eof_) return 0;
  if (fd_ >= 0) {
    ssize_t got;
    do got = ::read(fd_, dst, std::min<std::size_t>(want, std::size_t{1} << 30));
    while (got < 0 && errno == EINTR);
    if (got < 0)
      throw DataError(path_ + ":" + std::to_string(line_number_ + 1) + ": read error: " + std::strerror(errno));
    if (got == 0) eof_ = true;
    bytes_ += static_cast<std::uint64_t>(got);
    return static_cast<std::size_t>(got);
  }
  const int got = gzread(as_gz(gz_), dst, static_cast<unsigned>(std::min<std::size_t>(want, 1u << 30)));
  if (got < 0) {
    int code = 0;
    const char* msg = gzerror(as_gz(gz_), &code);
    throw DataError(path_ + ":" + std::to_string(line_number_ + 1) + ": read error: " + (msg ? msg : "unknown"));
  }
  if (got == 0) {
    int code = 0;
    const char* msg = gzerror(as_gz(gz_), &code);
    // A gzip stream cut short reads as a clean end of data in zlib 1.2.x with Z_BUF_ERROR.
    if (code != Z_OK && code != Z_BUF_ERROR)
      throw DataError(path_ + ":" + std::to_string(line_number_ + 1) + ": read error: " + (msg ? msg : "unknown"));
    eof_ = true;
    return 0;
  }
  bytes_ += static_cast<std::uint64_t>(got);
  return static_cast<std::size_t>(got);
}

// Moves the unread tail to the front and appends one more block. Returns false when nothing
// more could be read.
bool LineReader::refill() {
  if (eof_) return false;
  const std::size_t tail = end_ - begin_;
  if (tail > 0 && begin_ > 0) std::memmove(buffer_.data(), buffer_.data() + begin_, tail);
  begin_ = 0;
  end_ = tail;
  if (buffer_.size() - end_ < block_ / 2) buffer_.resize(buffer_.size() + block_);  // a very long line
  const std::size_t got = read_into(buffer_.data() + end_, buffer_.size() - end_);
  end_ += got;
  return got > 0;
}

bool LineReader::next(std::string_view& line) {
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const void* nl = std::memchr(start, '\n', end_ - begin_);
    if (nl) {
      const char* stop = static_cast<const char*>(nl);
      std::size_t len = static_cast<std::size_t>(stop - start);
      begin_ += len + 1;
      if (len > 0 && start[len - 1] == '\r') --len;
      line = std::string_view(start, len);
      ++line_number_;
      last_had_newline_ = true;
      return true;
    }
    if (!refill()) {
      if (begin_ == end_) return false;
      // The file ends without a newline: hand out what is left.
      start = buffer_.data() + begin_;
      line = std::string_view(start, end_ - begin_);
      begin_ = end_;
      ++line_number_;
      last_had_newline_ = false;
      return true;
    }
  }
}

std::size_t LineReader::take_lines(std::size_t n, TextBuffer& out) {
  last_had_newline_ = true;
  // What the buffer holds first.
  std::size_t want = n;
  const char* start = buffer_.data() + begin_;
  const char* p = past_newlines(start, buffer_.data() + end_, want);
  out.append(start, p);
  begin_ += static_cast<std::size_t>(p - start);
  if (want > 0) {
    // The rest straight from the file into out, after the partial line the buffer ends with. Each
    // read is sized by the mean line of the last call (a dump's frames are alike; a frame's first
    // rows, its walls', are shorter than the rest), else of this call's lines so far: what is read
    // past the n-th line, a few kB, holds the next frame's header lines (no 1 MB refill for them).
    const std::size_t taken_first = n - want;
    if (mean_line_ == 0 && taken_first > 0) mean_line_ = out.size() / taken_first + 1;
    const std::size_t mean = mean_line_ > 0 ? mean_line_ : 128;
    std::size_t line_start = out.size();  // after the last newline taken
    out.append(buffer_.data() + begin_, buffer_.data() + end_);
    begin_ = end_ = 0;
    std::size_t scanned = out.size();  // out[line_start, scanned) holds no newline
    while (want > 0) {
      const std::size_t expected = mean * want;
      const std::size_t chunk = expected + expected / 32 + kReadPastLines;  // frames differ by a few %
      const std::size_t got = read_into(out.grow(chunk), chunk);
      out.drop(chunk - got);
      if (got == 0) break;  // the end of the file
      const char* from = out.data() + scanned;
      const char* stop = out.data() + out.size();
      const char* q = past_newlines(from, stop, want);
      if (q != from) line_start = static_cast<std::size_t>(q - out.data());
      scanned = out.size();
      if (want == 0) {  // the bytes after the n-th line go back to the buffer
        const std::size_t extra = static_cast<std::size_t>(stop - q);
        if (buffer_.size() < extra) buffer_.resize(extra);
        std::memcpy(buffer_.data(), q, extra);
        end_ = extra;
        out.drop(extra);
      }
    }
    if (want > 0 && out.size() > line_start) {  // the file ends without a newline: one more line
      --want;
      last_had_newline_ = false;
    }
  }
  const std::size_t taken = n - want;
  if (taken > 0) mean_line_ = out.size() / taken + 1;
  line_number_ += static_cast<std::int64_t>(taken);
  return taken;
}

void TextBuffer::clear() {
  size_ = 0;
  if (data_) data_[0] = '\0';
}

char* TextBuffer::grow(std::size_t n) {
  if (size_ + n + 1 > capacity_) {
    const std::size_t capacity = std::max(size_ + n + 1, 2 * capacity_);
    std::unique_ptr<char[]> bigger(new char[capacity]);
    if (size_ > 0) std::memcpy(bigger.get(), data_.get(), size_);
    data_ = std::move(bigger);
    capacity_ = capacity;
  }
  char* at = data_.get() + size_;
  size_ += n;
  data_[size_] = '\0';
  return at;
}

void TextBuffer::append(const char* first, const char* last) {
  const std::size_t n = static_cast<std::size_t>(last - first);
  if (n > 0) std::memcpy(grow(n), first, n);
}

void TextBuffer::drop(std::size_t n) {
  size_ -= std::min(n, size_);
  if (data_) data_[size_] = '\0';
}

}  // namespace rodflow::io
