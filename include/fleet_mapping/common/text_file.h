#pragma once
// A whole text file as a string ("" when it cannot be read).
#include <fstream>
#include <sstream>
#include <string>

namespace fleet_mapping {

inline std::string readTextFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace fleet_mapping
