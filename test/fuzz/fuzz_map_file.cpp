// libFuzzer target: a map_server yaml and its image (input: yaml NUL image bytes; the image is saved as the
// name the yaml gives, map.pgm when it gives none that can be written). loadMapFile must load it or throw
// MapFileError: no other exception, no crash, no grid whose size disagrees with its cells.
#include <cstdlib>

#include "fleet_mapping/common/map_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> part = fm_fuzz::split(data, size, 2);
  if (fm_fuzz::namesADevice(part[0])) return 0;
  const std::filesystem::path dir = fm_fuzz::scratch("map_file");
  fm_fuzz::writeFile(dir / "map.yaml", part[0]);
  fm_fuzz::writeFile(dir / "map.pgm", part[1]);
  fm_fuzz::writeFile(dir / "map.png", part[1]);
  try {
    const fleet_mapping::OccupancyGridData g = fleet_mapping::loadMapFile((dir / "map.yaml").string());
    if (g.width <= 0 || g.height <= 0 || g.data.size() != g.cells()) std::abort();
    if (!(g.resolution > 0.0) || !std::isfinite(g.origin.x()) || !std::isfinite(g.origin.y()) || !std::isfinite(g.yaw)) std::abort();
  } catch (const fleet_mapping::MapFileError&) {
  }
  return 0;
}
