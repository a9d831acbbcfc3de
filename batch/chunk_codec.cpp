#include "batch/chunk_codec.hpp"

#include <libdeflate.h>

#include <cstring>
#include <memory>
#include <stdexcept>

namespace sixdof::batch::codec {
namespace {

constexpr std::size_t kElement = sizeof(double);

// One compressor and decompressor per thread: libdeflate's objects are not
// shared between threads, and allocating them per chunk costs ~0.5 MB each.
struct Coders {
  std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor{
      libdeflate_alloc_compressor(kDeflateLevel), libdeflate_free_compressor};
  std::unique_ptr<libdeflate_decompressor, decltype(&libdeflate_free_decompressor)> decompressor{
      libdeflate_alloc_decompressor(), libdeflate_free_decompressor};
  std::vector<unsigned char> scratch;
};

Coders& coders() {
  thread_local Coders c;
  if (!c.compressor || !c.decompressor) throw std::bad_alloc();
  return c;
}

}  // namespace

std::vector<unsigned char> shuffle_deflate(const double* values, std::size_t count) {
  Coders& c = coders();
  // Byte j of element i goes to j * count + i (HDF5's H5Z_FILTER_SHUFFLE).
  const auto* in = reinterpret_cast<const unsigned char*>(values);
  c.scratch.resize(count * kElement);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < kElement; ++j) c.scratch[j * count + i] = in[i * kElement + j];
  std::vector<unsigned char> out(libdeflate_zlib_compress_bound(c.compressor.get(), c.scratch.size()));
  const std::size_t n =
      libdeflate_zlib_compress(c.compressor.get(), c.scratch.data(), c.scratch.size(), out.data(), out.size());
  if (n == 0) throw std::runtime_error("deflate: output larger than its bound");
  out.resize(n);
  return out;
}

void inflate_unshuffle(const unsigned char* bytes, std::size_t size, double* values, std::size_t count) {
  Coders& c = coders();
  c.scratch.resize(count * kElement);
  std::size_t actual = 0;
  if (libdeflate_zlib_decompress(c.decompressor.get(), bytes, size, c.scratch.data(), c.scratch.size(), &actual) !=
          LIBDEFLATE_SUCCESS ||
      actual != c.scratch.size())
    throw std::runtime_error("a compressed chunk does not decode to " + std::to_string(count) + " values");
  auto* out = reinterpret_cast<unsigned char*>(values);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < kElement; ++j) out[i * kElement + j] = c.scratch[j * count + i];
}

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  return libdeflate_crc32(crc, data, size);
}

}  // namespace sixdof::batch::codec
