#pragma once
// What the file fuzz targets share: the input split into parts at NUL bytes, and files in a directory of this
// process's own (the loaders under test read files). Paths into /dev, /proc or /sys are refused up front: a
// map yaml naming /dev/zero would make any loader read for ever, which is not the loader's fault.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fm_fuzz {

// The input's parts, split at the first `parts - 1` NUL bytes (missing parts are empty).
inline std::vector<std::string> split(const uint8_t* data, size_t size, size_t parts) {
  std::vector<std::string> out(1);
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0 && out.size() < parts) out.emplace_back();
    else out.back().push_back(static_cast<char>(data[i]));
  }
  out.resize(parts);
  return out;
}

inline bool namesADevice(const std::string& text) {
  for (const char* bad : {"/dev", "/proc", "/sys"})
    if (text.find(bad) != std::string::npos) return true;
  return false;
}

// A scratch directory for this process, emptied on each call.
inline std::filesystem::path scratch(const char* target) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (std::string("fm_") + target + "_" + std::to_string(::getpid()));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace fm_fuzz
