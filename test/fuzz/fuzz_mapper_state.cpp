// libFuzzer target: a mapper's saved state, what a restarted mapper resumes from (input: the correction file
// NUL the objects file NUL the map yaml NUL its image). loadMapperState must load it or throw MapFileError: no
// other exception, no crash, no non-finite correction or object.
#include <cmath>
#include <cstdlib>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/mapping/mapper_state_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> part = fm_fuzz::split(data, size, 4);
  if (fm_fuzz::namesADevice(part[2])) return 0;
  const std::filesystem::path dir = fm_fuzz::scratch("mapper_state");
  fm_fuzz::writeFile(dir / "map_state.yaml", part[0]);
  fm_fuzz::writeFile(dir / "map_objects.yaml", part[1]);
  fm_fuzz::writeFile(dir / "map.yaml", part[2]);
  fm_fuzz::writeFile(dir / "map.pgm", part[3]);
  try {
    const auto s = fleet_mapping::mapping::loadMapperState((dir / "map").string());
    if (!s) std::abort();  // map.yaml is there
    if (!std::isfinite(s->map_to_odom.x) || !std::isfinite(s->map_to_odom.y) || !std::isfinite(s->map_to_odom.yaw)) std::abort();
    for (const auto& o : s->objects)
      if (!o.position.allFinite() || !std::isfinite(o.belief)) std::abort();
    if (s->map.data.size() != s->map.cells()) std::abort();
  } catch (const fleet_mapping::MapFileError&) {
  }
  return 0;
}
