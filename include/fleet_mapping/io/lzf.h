#pragma once
// LZF decompression (the format of PCD's binary_compressed data, liblzf's): literal runs and back references
// into what was already unpacked. No PCL here.
#include <cstddef>
#include <cstdint>

namespace fleet_mapping {
namespace io {

// Unpacks in[0, in_size) into out[0, out_size); the bytes written, or 0 when the input is malformed or does not
// fit (a reference before the start, a run past either end).
size_t lzfDecompress(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_size);

}  // namespace io
}  // namespace fleet_mapping
