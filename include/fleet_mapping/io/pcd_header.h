#pragma once
// A PCD file's header (PCD v0.7: FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT POINTS DATA), parsed and checked
// against the file before PCL reads it: PCL 1.13's reader crashes on an empty file and trusts the header's sizes.
// No PCL here.
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace fleet_mapping {
namespace io {

struct PcdHeader {
  std::vector<std::string> fields;
  std::vector<int> sizes, counts;
  std::vector<char> types;        // 'I', 'U' or 'F'
  long long width = 0, height = 1;
  std::string data;               // "ascii", "binary" or "binary_compressed"
  size_t data_offset = 0;         // bytes from the file's start to the first data byte
  size_t pointBytes() const;
  size_t points() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

constexpr size_t kMaxPcdPoints = size_t(1) << 28;  // 268 M points: larger is refused as too large for memory

// Reads the header from in (at the file's start) and checks it, and the data's size for binary files, against
// file_size. False with why naming the line or field at fault.
bool readPcdHeader(std::istream& in, size_t file_size, PcdHeader& h, std::string& why);

}  // namespace io
}  // namespace fleet_mapping
