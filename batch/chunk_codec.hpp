// The store's chunk encoding: HDF5's shuffle filter (element size 8)
// followed by a zlib-format deflate stream, written by libdeflate. That is
// exactly the pipeline HDF5's built-in shuffle + deflate filters decode, so
// the compressed bytes go into the file with H5Dwrite_chunk and any HDF5
// reader (h5py, h5dump, netCDF) opens the store without a plug-in.
// libdeflate rather than zlib: the same format at a fraction of the time
// (docs/performance.md, "Store"); neither depends on the thread.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sixdof::batch::codec {

// Deflate level of the store's chunks. After the shuffle most of the gain is
// there at level 1 (measured on case-9 histories, docs/performance.md).
inline constexpr int kDeflateLevel = 1;
// A byte plane above this empirical entropy (bits per byte; uniform noise
// measures ~7.9 over a 2,400-byte plane) is stored, not deflated: deflate
// could gain at most (8 - H) / 8 of it, under 7 %, at most of the time.
inline constexpr double kNoiseBits = 7.5;

// shuffle(8) + zlib deflate of `count` doubles.
std::vector<unsigned char> shuffle_deflate(const double* values, std::size_t count);
// The inverse; throws std::runtime_error when the bytes are not such a
// stream of exactly `count` doubles.
void inflate_unshuffle(const unsigned char* bytes, std::size_t size, double* values, std::size_t count);

// CRC-32 (zlib's polynomial), for the journal's records.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace sixdof::batch::codec
