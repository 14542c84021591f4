// libFuzzer target: a world file's yaml (input: yaml NUL bytes of an image it may name as map.pgm).
// parseWorld must build the world or throw a std::runtime_error / std::invalid_argument naming the problem.
#include <stdexcept>

#include "fleet_mapping/sim/world_loader.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> part = fm_fuzz::split(data, size, 2);
  if (fm_fuzz::namesADevice(part[0])) return 0;
  const std::filesystem::path dir = fm_fuzz::scratch("world_file");
  fm_fuzz::writeFile(dir / "map.pgm", part[1]);
  try {
    fleet_mapping::sim::parseWorld(part[0], "fuzz.yaml", dir.string());
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
