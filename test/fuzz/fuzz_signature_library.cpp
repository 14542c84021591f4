// libFuzzer target: a signature library with one object and two recorded views (input: view NUL view).
// Loading must keep the good views and list the bad files in problems(); matching a signature must give a
// finite distance and a confidence in [0, 1].
#include <cmath>
#include <cstdlib>

#include "fleet_mapping/recognition/signature_library.h"
#include "fuzz_input.h"

namespace fr = fleet_mapping::recognition;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> part = fm_fuzz::split(data, size, 2);
  const std::filesystem::path dir = fm_fuzz::scratch("signature_library");
  std::filesystem::create_directories(dir / "crate");
  fm_fuzz::writeFile(dir / "crate" / "view_000.vfh", part[0]);
  fm_fuzz::writeFile(dir / "crate" / "view_001.vfh", part[1]);
  const fr::SignatureLibrary library(dir.string());
  if (library.views().size() + library.problems().size() < 2) std::abort();  // a file neither loaded nor reported
  fr::Signature probe{};
  probe.fill(1.0f / probe.size());
  const fr::Match m = library.match(probe, 0.5);
  if (!library.views().empty() && !std::isfinite(m.distance)) std::abort();
  if (!(m.confidence >= 0.0 && m.confidence <= 1.0)) std::abort();
  return 0;
}
