// SHA-256 (common/sha256.h) against the FIPS 180-4 known answers (NIST's example values for
// "abc", the empty message, the 448-bit two-block message and one million 'a'), through both
// entry points: a byte string and a file streamed in blocks.
#include "rodflow/common/sha256.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow {
namespace {

struct KnownAnswer {
  const char* label;
  std::string message;
  const char* digest;
};

std::vector<KnownAnswer> known_answers() {
  return {
      {"abc", "abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
      {"empty", "", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
      {"448-bit", "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
       "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"},
      {"million-a", std::string(1000000, 'a'), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"},
  };
}

TEST(Sha256, StringKnownAnswers) {
  for (const auto& k : known_answers()) EXPECT_EQ(sha256_hex(k.message), k.digest) << k.label;
}

TEST(Sha256, FileKnownAnswers) {
  // The million-'a' file is smaller than the 1 MiB read block; the repeated one spans blocks.
  test::TempDir dir;
  for (const auto& k : known_answers()) {
    const auto path = dir / (std::string(k.label) + ".bin");
    std::ofstream(path, std::ios::binary) << k.message;
    EXPECT_EQ(sha256_file(path), k.digest) << k.label;
  }
}

TEST(Sha256, FileLargerThanOneReadBlock) {
  // 3 MiB + 5 bytes: the file digest equals the string digest of the same bytes.
  test::TempDir dir;
  std::string bytes(3 * (1 << 20) + 5, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 131 % 251);
  std::ofstream(dir / "big.bin", std::ios::binary) << bytes;
  EXPECT_EQ(sha256_file(dir / "big.bin"), sha256_hex(bytes));
}

TEST(Sha256, UnreadablePathsAreDataErrors) {
  test::TempDir dir;
  EXPECT_THROW(sha256_file(dir / "missing.bin"), DataError);
  EXPECT_THROW(sha256_file(dir.path()), DataError);
}

}  // namespace
}  // namespace rodflow
