#include "datasets/core/sha256.h"

#include <openssl/evp.h>

#include <cstdio>

#include "datasets/core/atomic_file.h"

namespace perceptbench {
namespace {

std::string ToHex(const unsigned char* digest, unsigned int n) {
  static const char* kHex = "0123456789abcdef";
  std::string out(n * 2, '0');
  for (unsigned int i = 0; i < n; ++i) {
    out[2 * i] = kHex[digest[i] >> 4];
    out[2 * i + 1] = kHex[digest[i] & 15];
  }
  return out;
}

}  // namespace

std::string Sha256Hex(std::string_view data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  PB_CHECK(EVP_Digest(data.data(), data.size(), digest, &n, EVP_sha256(), nullptr) == 1);
  return ToHex(digest, n);
}

Result<std::string> Sha256File(const std::string& path) {
  PB_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  return Sha256Hex(bytes);
}

Sha256Builder::Sha256Builder() : ctx_(EVP_MD_CTX_new()) {
  PB_CHECK(ctx_ != nullptr);
  PB_CHECK(EVP_DigestInit_ex(static_cast<EVP_MD_CTX*>(ctx_), EVP_sha256(), nullptr) == 1);
}

Sha256Builder::~Sha256Builder() { EVP_MD_CTX_free(static_cast<EVP_MD_CTX*>(ctx_)); }

Sha256Builder& Sha256Builder::Add(std::string_view field) {
  const std::string len = std::to_string(field.size()) + ":";
  EVP_DigestUpdate(static_cast<EVP_MD_CTX*>(ctx_), len.data(), len.size());
  EVP_DigestUpdate(static_cast<EVP_MD_CTX*>(ctx_), field.data(), field.size());
  return *this;
}

Sha256Builder& Sha256Builder::Add(double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", value);
  return Add(std::string_view(buf));
}

Sha256Builder& Sha256Builder::Add(long long value) { return Add(std::string_view(std::to_string(value))); }

std::string Sha256Builder::Hex() {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  PB_CHECK(EVP_DigestFinal_ex(static_cast<EVP_MD_CTX*>(ctx_), digest, &n) == 1);
  return ToHex(digest, n);
}

}  // namespace perceptbench
