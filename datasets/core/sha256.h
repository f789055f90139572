// SHA-256 (OpenSSL) for content-addressed cache keys, config hashes and report integrity.
#pragma once

#include <string>
#include <string_view>

#include "datasets/core/status.h"

namespace perceptbench {

/// Lower-case hex SHA-256 of `data`.
std::string Sha256Hex(std::string_view data);
/// Lower-case hex SHA-256 of a file's bytes.
Result<std::string> Sha256File(const std::string& path);

/// Incremental hasher: feed fields in a fixed order; Add() separates fields unambiguously
/// (length-prefixed), so ("ab","c") and ("a","bc") differ.
class Sha256Builder {
 public:
  Sha256Builder();
  ~Sha256Builder();
  Sha256Builder(const Sha256Builder&) = delete;
  Sha256Builder& operator=(const Sha256Builder&) = delete;
  Sha256Builder& Add(std::string_view field);
  Sha256Builder& Add(double value);  // hashed as its 17-significant-digit decimal text
  Sha256Builder& Add(long long value);
  std::string Hex();  // finishes the hash; the builder must not be used afterwards

 private:
  void* ctx_;  // EVP_MD_CTX*
};

}  // namespace perceptbench
