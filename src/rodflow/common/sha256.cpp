// SHA-256 (FIPS 180-4) through OpenSSL's EVP digest interface (libcrypto): the provenance hashes
// of every input (sha256.h).
#include "rodflow/common/sha256.h"

#include <openssl/evp.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>

#include "rodflow/common/error.h"

namespace rodflow {
namespace {

// One running digest; throws Error when OpenSSL cannot provide SHA-256 (a broken installation).
class Digest {
 public:
  Digest() : context_(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
    if (!context_ || EVP_DigestInit_ex(context_.get(), EVP_sha256(), nullptr) != 1)
      throw Error("SHA-256: OpenSSL cannot initialise the digest");
  }
  void update(const void* data, std::size_t size) {
    if (size > 0 && EVP_DigestUpdate(context_.get(), data, size) != 1) throw Error("SHA-256: OpenSSL digest update failed");
  }
  std::string hex() {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int size = 0;
    if (EVP_DigestFinal_ex(context_.get(), digest, &size) != 1) throw Error("SHA-256: OpenSSL digest failed");
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    out.reserve(2 * size);
    for (unsigned int i = 0; i < size; ++i) {
      out.push_back(kDigits[digest[i] >> 4]);
      out.push_back(kDigits[digest[i] & 0x0f]);
    }
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> context_;
};

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  Digest d;
  d.update(bytes.data(), bytes.size());
  return d.hex();
}

std::string sha256_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw DataError(path.string() + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": cannot open for hashing (" + std::strerror(errno) + ")");
  Digest d;
  // 64 kB blocks, left uninitialised: a zeroed 1 MB block cost more than hashing a small file
  // (an mmap and 256 page faults per call; 80% of the manifest reader's time under ASan).
  constexpr std::size_t kBlock = 64 * 1024;
  const std::unique_ptr<char[]> buffer(new char[kBlock]);
  while (in) {
    in.read(buffer.get(), static_cast<std::streamsize>(kBlock));
    d.update(buffer.get(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw DataError(path.string() + ": read failed while hashing (" + std::strerror(errno) + ")");
  return d.hex();
}

}  // namespace rodflow
