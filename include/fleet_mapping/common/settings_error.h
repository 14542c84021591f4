#pragma once
// The one exception type settings validation throws: its message names the offending field.
#include <stdexcept>
#include <string>

namespace fleet_mapping {

class SettingsError : public std::invalid_argument {
 public:
  explicit SettingsError(const std::string& what) : std::invalid_argument(what) {}
};

// Throws SettingsError("<field>: <why>") unless ok.
inline void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw SettingsError(field + ": " + why);
}

}  // namespace fleet_mapping
