#include "fleet_mapping/io/lzf.h"

#include <cstring>

namespace fleet_mapping {
namespace io {

size_t lzfDecompress(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_size) {
  size_t i = 0, o = 0;
  while (i < in_size) {
    const unsigned ctrl = in[i++];
    if (ctrl < 32) {  // a literal run of ctrl + 1 bytes
      const size_t n = ctrl + 1;
      if (n > in_size - i || n > out_size - o) return 0;
      std::memcpy(out + o, in + i, n);
      i += n, o += n;
      continue;
    }
    size_t n = ctrl >> 5;  // a back reference: length - 2 (7: one more length byte), then the distance's low byte
    if (n == 7) {
      if (i >= in_size) return 0;
      n += in[i++];
    }
    if (i >= in_size) return 0;
    const size_t distance = ((static_cast<size_t>(ctrl & 0x1f) << 8) | in[i++]) + 1;
    n += 2;
    if (distance > o || n > out_size - o) return 0;
    for (size_t k = 0; k < n; ++k, ++o) out[o] = out[o - distance];  // byte by byte: the runs may overlap
  }
  return o;
}

}  // namespace io
}  // namespace fleet_mapping
