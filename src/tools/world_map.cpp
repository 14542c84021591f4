// world_map WORLD.yaml OUT_BASE [--resolution M] [--band ZMIN ZMAX]: the world's ground-truth map as map_server
// files (OUT_BASE.yaml + .pgm): cells whose centre lies in something reaching into the height band are occupied,
// the rest free. For a building map the robots localise on (config/maps/ holds the office's).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/sim/world_loader.h"
#include "fleet_mapping/sim/world_raster.h"

namespace fm = fleet_mapping;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: world_map WORLD.yaml OUT_BASE [--resolution M] [--band ZMIN ZMAX]\n");
    return 2;
  }
  double resolution = 0.05, zmin = 0.02, zmax = 0.40;  // the tracked robot's height band
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--resolution" && i + 1 < argc) resolution = std::atof(argv[++i]);
    else if (a == "--band" && i + 2 < argc) zmin = std::atof(argv[++i]), zmax = std::atof(argv[++i]);
    else return std::fprintf(stderr, "world_map: unknown argument '%s'\n", a.c_str()), 2;
  }
  if (!(resolution > 0.0) || !(zmax > zmin)) return std::fprintf(stderr, "world_map: bad resolution or band\n"), 2;
  try {
    const fm::sim::OccupancyRaster r = fm::sim::rasterizeWorld(fm::sim::loadWorldFile(argv[1]), resolution, zmin, zmax);
    fm::OccupancyGridData g;
    g.width = r.width, g.height = r.height, g.resolution = r.resolution, g.origin = r.origin;
    g.data.resize(r.occupied.size());
    for (size_t i = 0; i < r.occupied.size(); ++i) g.data[i] = r.occupied[i] ? 100 : 0;
    std::printf("%s: %d x %d cells at %.3f m\n", fm::saveMapFile(g, argv[2]).c_str(), g.width, g.height, resolution);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "world_map: %s\n", e.what());
    return 1;
  }
  return 0;
}
