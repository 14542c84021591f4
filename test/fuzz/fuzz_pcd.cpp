// libFuzzer target: a PCD file (any bytes). loadPcdXyz must read it or say why: no exception, no crash, and a
// cloud whose size matches width x height.
#include <cstdlib>

#include "fleet_mapping/io/pcd_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path dir = fm_fuzz::scratch("pcd");
  fm_fuzz::writeFile(dir / "cloud.pcd", std::string(reinterpret_cast<const char*>(data), size));
  fleet_mapping::io::XyzCloud cloud;
  std::string why;
  if (fleet_mapping::io::loadPcdXyz((dir / "cloud.pcd").string(), cloud, why) &&
      cloud.points.size() != static_cast<size_t>(cloud.width) * static_cast<size_t>(cloud.height))
    std::abort();
  return 0;
}
