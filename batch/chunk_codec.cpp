#include "batch/chunk_codec.hpp"

#include <libdeflate.h>

#include <cmath>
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

// Empirical entropy of a byte plane, in bits per byte.
double byte_entropy(const unsigned char* p, std::size_t n) {
  std::size_t histogram[256] = {};
  for (std::size_t i = 0; i < n; ++i) ++histogram[p[i]];
  double h = 0.0;
  for (std::size_t c : histogram)
    if (c) {
      const double q = static_cast<double>(c) / static_cast<double>(n);
      h -= q * std::log2(q);
    }
  return h;
}

}  // namespace

std::vector<unsigned char> shuffle_deflate(const double* values, std::size_t count) {
  Coders& c = coders();
  // Byte j of element i goes to j * count + i (HDF5's H5Z_FILTER_SHUFFLE):
  // plane 0 holds the least significant bytes, plane 7 sign and exponent.
  const auto* in = reinterpret_cast<const unsigned char*>(values);
  c.scratch.resize(count * kElement);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < kElement; ++j) c.scratch[j * count + i] = in[i * kElement + j];
  // The low mantissa planes of simulated doubles are noise: deflate spends
  // most of its time on them and gains nothing. Leading planes whose byte
  // entropy is above kNoiseBits go into the stream as stored blocks (what
  // deflate itself would emit for them, at memcpy speed), the rest through
  // libdeflate; one valid zlib stream either way (RFC 1950/1951), which
  // HDF5's deflate filter and zlib decode as any other.
  std::size_t stored_planes = 0;
  while (stored_planes < kElement && byte_entropy(c.scratch.data() + stored_planes * count, count) > kNoiseBits)
    ++stored_planes;
  const std::size_t stored = stored_planes * count, total = c.scratch.size();
  const std::size_t blocks = (stored + 65534) / 65535;
  std::vector<unsigned char> out(2 + stored + 5 * blocks + 4 +
                                 libdeflate_deflate_compress_bound(c.compressor.get(), total - stored));
  std::size_t o = 0;
  out[o++] = 0x78;  // zlib header: deflate, 32 KiB window
  out[o++] = 0x01;  // no dictionary, fastest-compression hint; (0x78 << 8 | 0x01) % 31 == 0
  for (std::size_t at = 0; at < stored;) {
    const std::size_t len = std::min<std::size_t>(65535, stored - at);
    const bool last = at + len == stored && stored == total;
    out[o++] = last ? 0x01 : 0x00;  // BFINAL, BTYPE 00 (stored), padding to the byte
    out[o++] = static_cast<unsigned char>(len & 0xff);
    out[o++] = static_cast<unsigned char>(len >> 8);
    out[o++] = static_cast<unsigned char>(~len & 0xff);
    out[o++] = static_cast<unsigned char>((~len >> 8) & 0xff);
    std::memcpy(out.data() + o, c.scratch.data() + at, len);
    o += len;
    at += len;
  }
  if (stored < total || total == 0) {
    const std::size_t n = libdeflate_deflate_compress(c.compressor.get(), c.scratch.data() + stored, total - stored,
                                                      out.data() + o, out.size() - o - 4);
    if (n == 0) throw std::runtime_error("deflate: output larger than its bound");
    o += n;
  }
  const std::uint32_t adler = libdeflate_adler32(1, c.scratch.data(), total);
  for (int shift : {24, 16, 8, 0}) out[o++] = static_cast<unsigned char>(adler >> shift);
  out.resize(o);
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
