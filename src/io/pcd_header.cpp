#include "fleet_mapping/io/pcd_header.h"

#include <cstdint>
#include <cstring>
#include <sstream>

namespace fleet_mapping {
namespace io {
namespace {

// The values after the keyword of one header line, as integers; false when one is not a plain integer.
bool integers(std::istringstream& line, std::vector<long long>& out) {
  out.clear();
  for (std::string word; line >> word;) {
    char* end = nullptr;
    const long long v = std::strtoll(word.c_str(), &end, 10);
    if (end == word.c_str() || *end != '\0') return false;
    out.push_back(v);
  }
  return true;
}

// The fields' sizes, types and counts agree with each other and with the PCD rules.
bool fieldsAgree(PcdHeader& h, std::string& why) {
  const size_t n = h.fields.size();
  if (n == 0 || n > 256) return why = "FIELDS: none, or more than 256", false;
  if (h.counts.empty()) h.counts.assign(n, 1);  // COUNT may be left out
  if (h.sizes.size() != n || h.types.size() != n || h.counts.size() != n)
    return why = "FIELDS, SIZE, TYPE and COUNT do not have one entry per field", false;
  for (size_t i = 0; i < n; ++i) {
    const int s = h.sizes[i];
    if (s != 1 && s != 2 && s != 4 && s != 8) return why = "SIZE of " + h.fields[i] + " is not 1, 2, 4 or 8", false;
    if (h.types[i] != 'I' && h.types[i] != 'U' && h.types[i] != 'F') return why = "TYPE of " + h.fields[i] + " is not I, U or F", false;
    if (h.types[i] == 'F' && s < 4) return why = "TYPE F of " + h.fields[i] + " needs SIZE 4 or 8", false;
    if (h.counts[i] < 1 || h.counts[i] > 4096) return why = "COUNT of " + h.fields[i] + " is not 1..4096", false;
  }
  return true;
}

// Binary data must be there in full; compressed data must say sizes that fit.
bool dataFits(const PcdHeader& h, std::istream& in, size_t file_size, std::string& why) {
  const size_t left = file_size > h.data_offset ? file_size - h.data_offset : 0;
  const size_t need = h.points() * h.pointBytes();
  if (h.data == "binary" && left < need)
    return why = "binary data: " + std::to_string(left) + " bytes, the header says " + std::to_string(need), false;
  if (h.data != "binary_compressed") return true;
  uint8_t sizes[8];
  if (left < 8 || !in.read(reinterpret_cast<char*>(sizes), 8)) return why = "binary_compressed data: no sizes", false;
  uint32_t compressed = 0, uncompressed = 0;
  std::memcpy(&compressed, sizes, 4), std::memcpy(&uncompressed, sizes + 4, 4);
  if (compressed > left - 8) return why = "binary_compressed data: shorter than its compressed size", false;
  if (uncompressed != need) return why = "binary_compressed data: unpacks to " + std::to_string(uncompressed) + " bytes, the header says " + std::to_string(need), false;
  return true;
}

}  // namespace

size_t PcdHeader::pointBytes() const {
  size_t b = 0;
  for (size_t i = 0; i < sizes.size() && i < counts.size(); ++i) b += static_cast<size_t>(sizes[i]) * counts[i];
  return b;
}

bool readPcdHeader(std::istream& in, size_t file_size, PcdHeader& h, std::string& why) {
  h = PcdHeader{};
  if (file_size == 0) return why = "empty file", false;
  long long points = -1;
  std::vector<long long> v;
  for (std::string text; std::getline(in, text);) {
    if (text.size() > 65536) return why = "a header line longer than 64 KB", false;
    for (const char ch : text) {  // a header is ASCII text: PCL's reader splits a line at a NUL where we would not,
      const unsigned char c = static_cast<unsigned char>(ch);  // and read freed memory on bytes above 127
      if (c < 0x20 && ch != '\t' && ch != '\r') return why = "control characters in the header", false;
      if (c > 0x7e) return why = "non-ASCII bytes in the header (a PCD header is ASCII text)", false;
    }
    if (!text.empty() && text.back() == '\r') text.pop_back();  // CRLF files
    if (text.find_first_not_of(" \t") == std::string::npos || text.find('\r') != std::string::npos)
      return why = "a blank header line, or a carriage return inside one (PCL's reader misreads them)", false;
    std::istringstream line(text);
    std::string key;
    if (!(line >> key) || key[0] == '#') continue;
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") {
      for (std::string f; line >> f;) h.fields.push_back(f);
    } else if (key == "TYPE") {
      for (std::string t; line >> t;) h.types.push_back(t.size() == 1 ? t[0] : '?');
    } else if (key == "SIZE" || key == "COUNT") {
      if (!integers(line, v)) return why = key + ": not integers", false;
      std::vector<int>& to = key == "SIZE" ? h.sizes : h.counts;
      for (long long x : v) to.push_back(x < 0 || x > 1 << 20 ? -1 : static_cast<int>(x));
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (!integers(line, v) || v.size() != 1 || v[0] < 0 || v[0] > static_cast<long long>(kMaxPcdPoints))
        return why = key + ": not one integer in 0.." + std::to_string(kMaxPcdPoints), false;
      (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : points) = v[0];
    } else if (key == "DATA") {
      line >> h.data;
      if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
        return why = "DATA: '" + h.data + "' is not ascii, binary or binary_compressed", false;
      const std::streamoff at = in.tellg();
      h.data_offset = at < 0 ? file_size : static_cast<size_t>(at);
      break;
    } else {
      return why = "unknown header line '" + key + "'", false;
    }
  }
  if (h.data.empty()) return why = "no DATA line", false;
  if (!fieldsAgree(h, why)) return false;
  if (h.width < 1 || h.height < 1) return why = "WIDTH and HEIGHT must be >= 1", false;
  if (h.points() > kMaxPcdPoints) return why = "WIDTH x HEIGHT is more than " + std::to_string(kMaxPcdPoints) + " points", false;
  if (points >= 0 && static_cast<size_t>(points) != h.points()) return why = "POINTS is not WIDTH x HEIGHT", false;
  if (h.pointBytes() > 65536) return why = "a point of more than 64 KB", false;
  return dataFits(h, in, file_size, why);
}

}  // namespace io
}  // namespace fleet_mapping
