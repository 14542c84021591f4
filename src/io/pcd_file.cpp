// The x/y/z of a PCD file, read here (no PCL): the header by io/pcd_header.h, the body as ascii, binary or
// binary_compressed (LZF, the fields one after another). PCL 1.13's reader crashed on seven malformed files
// in fuzzing (freed memory, heap corruption, uncaught exceptions); this one refuses what it cannot read.
#include "fleet_mapping/io/pcd_file.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "fleet_mapping/io/lzf.h"
#include "fleet_mapping/io/pcd_header.h"

namespace fleet_mapping {
namespace io {
namespace {

// Where x, y and z are: bytes into a point (binary), the byte where their column starts (compressed, per point
// after that) and their place among a point's values (ascii).
struct XyzLayout {
  size_t offset[3] = {0, 0, 0}, column[3] = {0, 0, 0}, value[3] = {0, 0, 0};
  size_t values = 0;  // per point
};

// False (why) unless x, y and z are each one float32.
bool layoutOf(const PcdHeader& h, XyzLayout& l, std::string& why) {
  int found = 0;
  size_t offset = 0, column = 0;
  for (size_t i = 0; i < h.fields.size(); ++i) {
    const std::string& f = h.fields[i];
    if (f == "x" || f == "y" || f == "z") {
      if (h.sizes[i] != 4 || h.types[i] != 'F' || h.counts[i] != 1)
        return why = "field " + f + " is not one float32 (SIZE 4 TYPE F COUNT 1)", false;
      const int c = f[0] - 'x';
      l.offset[c] = offset, l.column[c] = column, l.value[c] = l.values, found |= 1 << c;
    }
    const size_t bytes = static_cast<size_t>(h.sizes[i]) * h.counts[i];
    offset += bytes, column += bytes * h.points(), l.values += h.counts[i];
  }
  return found == 7 || (why = "no x/y/z fields", false);
}

// One point per line, its values separated by blanks; "nan" where the sensor saw nothing.
bool readAscii(std::istream& in, size_t left, const PcdHeader& h, const XyzLayout& l, XyzCloud& out, std::string& why) {
  if (h.points() > left / (2 * l.values))  // "0 0 0\n" is the shortest point of three values
    return why = "ascii data: " + std::to_string(left) + " bytes cannot hold " + std::to_string(h.points()) + " points", false;
  out.points.resize(h.points());
  std::string line;
  for (size_t p = 0; p < h.points(); ++p) {
    if (!std::getline(in, line)) return why = "ascii data: " + std::to_string(p) + " points, the header says " + std::to_string(h.points()), false;
    std::istringstream words(line);
    size_t k = 0;
    for (std::string w; words >> w; ++k)
      for (int c = 0; c < 3; ++c)
        if (k == l.value[c]) {
          char* end = nullptr;
          out.points[p][c] = std::strtof(w.c_str(), &end);
          if (end == w.c_str() || *end != '\0') return why = "ascii data: point " + std::to_string(p) + ": '" + w + "' is not a number", false;
        }
    if (k != l.values) return why = "ascii data: point " + std::to_string(p) + " has " + std::to_string(k) + " values, not " + std::to_string(l.values), false;
  }
  return true;
}

void unpackBinary(const std::vector<uint8_t>& data, const PcdHeader& h, const XyzLayout& l, XyzCloud& out) {
  out.points.resize(h.points());
  const size_t step = h.pointBytes();
  for (size_t p = 0; p < h.points(); ++p)
    for (int c = 0; c < 3; ++c) std::memcpy(&out.points[p][c], &data[p * step + l.offset[c]], 4);
}

// Compressed: the uncompressed and compressed sizes (checked by the header), then LZF of the fields' columns.
bool readCompressed(std::istream& in, const PcdHeader& h, const XyzLayout& l, XyzCloud& out, std::string& why) {
  uint32_t sizes[2] = {0, 0};
  in.read(reinterpret_cast<char*>(sizes), 8);
  const size_t need = h.points() * h.pointBytes();
  if (need / 132 > sizes[0])  // LZF unpacks at most ~132 bytes from one: a lie about the size, not a real file
    return why = "binary_compressed data: " + std::to_string(sizes[0]) + " bytes cannot unpack to " + std::to_string(need), false;
  std::vector<uint8_t> packed(sizes[0]), columns(need);
  if (!in.read(reinterpret_cast<char*>(packed.data()), sizes[0]))
    return why = "binary_compressed data: shorter than its compressed size", false;
  if (lzfDecompress(packed.data(), packed.size(), columns.data(), columns.size()) != need)
    return why = "binary_compressed data: does not unpack to " + std::to_string(need) + " bytes", false;
  out.points.resize(h.points());
  for (size_t p = 0; p < h.points(); ++p)
    for (int c = 0; c < 3; ++c) std::memcpy(&out.points[p][c], &columns[l.column[c] + 4 * p], 4);
  return true;
}

bool readBody(std::istream& in, size_t left, const PcdHeader& h, const XyzLayout& l, XyzCloud& out, std::string& why) {
  if (h.data == "ascii") return readAscii(in, left, h, l, out, why);
  if (h.data == "binary_compressed") return readCompressed(in, h, l, out, why);
  std::vector<uint8_t> data(h.points() * h.pointBytes());  // the header checked that the file holds it
  if (!in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size())))
    return why = "binary data: shorter than the header says", false;
  unpackBinary(data, h, l, out);
  return true;
}

}  // namespace

bool loadPcdXyz(const std::string& path, XyzCloud& out, std::string& why) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return why = "cannot open PCD file '" + path + "'", false;
  const std::streamoff end = in.tellg();
  const size_t size = end > 0 ? static_cast<size_t>(end) : 0;
  in.seekg(0);
  PcdHeader h;
  XyzLayout l;
  XyzCloud cloud;
  if (!readPcdHeader(in, size, h, why) || !layoutOf(h, l, why)) return why = "'" + path + "': " + why, false;
  in.clear();
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  if (!readBody(in, size - std::min(size, h.data_offset), h, l, cloud, why)) return why = "'" + path + "': " + why, false;
  cloud.width = static_cast<int>(h.width), cloud.height = static_cast<int>(h.height);
  out = std::move(cloud);
  return true;
}

}  // namespace io
}  // namespace fleet_mapping
