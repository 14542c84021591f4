#pragma once
// Reads the mapper's settings from any ParamSource (config/mapper.yaml holds the defaults users edit).
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/mapping/mapper_settings.h"
#include "fleet_mapping/mapping/scan_matcher.h"

namespace fleet_mapping {
namespace mapping {

// Both validate; they throw SettingsError naming the field.
// Each key present overrides the given settings (the defaults when none are given).
MapperSettings readMapperSettings(const ParamSource& p, MapperSettings s = {});
MatcherSettings readMatcherSettings(const ParamSource& p, const std::string& ns = "matcher/", MatcherSettings m = {});

}  // namespace mapping
}  // namespace fleet_mapping
