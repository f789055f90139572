// Reading untrusted files whole, with a size limit decided before the bytes are read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "datasets/core/status.h"

namespace perceptbench {

/// The whole file when it holds at most `max_bytes`; a larger file is InvalidInput naming its size and
/// the limit, decided from its size before any byte is read (pipes and devices, which have no size,
/// are read up to max_bytes + 1 bytes). NotFound when absent, IoError when unreadable.
inline Result<std::string> ReadFileAtMost(const std::string& path, size_t max_bytes) {
  namespace fs = std::filesystem;
  auto too_big = [&](const std::string& size) {
    return InvalidInput(path + ": file is " + size + " bytes, over the limit of " + std::to_string(max_bytes));
  };
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    const uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > max_bytes) return too_big(std::to_string(size));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (!fs::exists(path, ec)) return NotFound(path + ": no such file");
    return IoError(path + ": cannot open for reading");
  }
  std::string text(max_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return IoError(path + ": read failed");
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > max_bytes) return too_big("more than " + std::to_string(max_bytes));
  return text;
}

}  // namespace perceptbench
