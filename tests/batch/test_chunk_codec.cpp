// The store's chunk encoding (batch/chunk_codec.hpp) checked against
// independent decoders: zlib (what HDF5's deflate filter calls) followed by
// an unshuffle written here from HDF5's definition of the shuffle filter,
// and HDF5 itself reading a chunk written with H5Dwrite_chunk.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <vector>

#include "batch/chunk_codec.hpp"

using namespace sixdof::batch;

namespace {

// zlib inflate, then byte j of element i from j * count + i.
std::vector<double> zlib_decode(const std::vector<unsigned char>& bytes, std::size_t count) {
  std::vector<unsigned char> shuffled(count * 8);
  uLongf size = static_cast<uLongf>(shuffled.size());
  EXPECT_EQ(uncompress(shuffled.data(), &size, bytes.data(), static_cast<uLong>(bytes.size())), Z_OK);
  EXPECT_EQ(size, shuffled.size());
  std::vector<double> out(count);
  auto* o = reinterpret_cast<unsigned char*>(out.data());
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < 8; ++j) o[i * 8 + j] = shuffled[j * count + i];
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Chunks of the kinds a store holds: a smooth trajectory with noisy low
// mantissa bits (planes stored), constants and zeros (all deflated), random
// bits (all stored), NaN padding, sizes around the 65,535-byte stored-block
// limit, and nothing at all.
std::vector<std::vector<double>> samples() {
  std::mt19937_64 rng(7);
  std::vector<std::vector<double>> out;
  for (std::size_t n : {0ul, 1ul, 3ul, 2408ul, 8191ul, 8192ul, 8193ul, 40000ul}) {
    std::vector<double> smooth(n), constant(n, 9.80665), zeros(n, 0.0), noise(n), padded(n);
    for (std::size_t i = 0; i < n; ++i) {
      smooth[i] = 30000.0 - 0.5 * 32.174 * std::pow(0.01 * static_cast<double>(i), 2) + std::sin(0.37 * i);
      const std::uint64_t bits = rng();
      std::memcpy(&noise[i], &bits, 8);
      padded[i] = i < n / 2 ? smooth[i] : std::numeric_limits<double>::quiet_NaN();
    }
    for (auto* v : {&smooth, &constant, &zeros, &noise, &padded}) out.push_back(*v);
  }
  return out;
}

}  // namespace

TEST(ChunkCodec, ZlibAndUnshuffleGiveBackEveryBit) {
  for (const std::vector<double>& v : samples()) {
    SCOPED_TRACE(v.size());
    const std::vector<unsigned char> bytes = codec::shuffle_deflate(v.data(), v.size());
    EXPECT_TRUE(same_bits(zlib_decode(bytes, v.size()), v));
    std::vector<double> back(v.size());
    codec::inflate_unshuffle(bytes.data(), bytes.size(), back.data(), back.size());
    EXPECT_TRUE(same_bits(back, v));
  }
}

TEST(ChunkCodec, CompressesWhatCanBeCompressedAndStoresNoise) {
  const auto all = samples();
  const std::vector<double>& smooth = all[30], &constant = all[31], &noise = all[33];  // n = 8193
  ASSERT_EQ(smooth.size(), 8193u);
  const std::size_t raw = smooth.size() * 8;
  // Sign and exponent planes of a trajectory deflate; its noisy planes cost
  // their size plus 5 bytes per stored block; constants almost vanish.
  EXPECT_LT(codec::shuffle_deflate(smooth.data(), smooth.size()).size(), raw * 9 / 10);
  EXPECT_LT(codec::shuffle_deflate(constant.data(), constant.size()).size(), raw / 100);
  const std::size_t noise_bytes = codec::shuffle_deflate(noise.data(), noise.size()).size();
  EXPECT_LE(noise_bytes, raw + 6 + 5 * (raw / 65535 + 1));
  EXPECT_GE(noise_bytes, raw);
}

TEST(ChunkCodec, DamagedStreamsAreRefused) {
  const auto all = samples();
  const std::vector<double>& v = all[25];  // n = 8192, smooth
  std::vector<unsigned char> bytes = codec::shuffle_deflate(v.data(), v.size());
  std::vector<double> back(v.size());
  EXPECT_THROW(codec::inflate_unshuffle(bytes.data(), bytes.size() / 2, back.data(), back.size()), std::runtime_error);
  EXPECT_THROW(codec::inflate_unshuffle(bytes.data(), bytes.size(), back.data(), back.size() - 1), std::runtime_error);
  bytes[bytes.size() - 1] ^= 0x5a;  // the Adler-32
  EXPECT_THROW(codec::inflate_unshuffle(bytes.data(), bytes.size(), back.data(), back.size()), std::runtime_error);
}

TEST(ChunkCodec, HdfFiveReadsChunksWrittenDirectly) {
  // A [4 x 2408] dataset in two chunks of [2 x 2408] with shuffle + deflate,
  // written with H5Dwrite_chunk from the codec, read back by HDF5's filters.
  const std::filesystem::path f = std::filesystem::temp_directory_path() / "sixdof_codec_h5.h5";
  const auto all = samples();
  const std::vector<double>& smooth = all[15];  // n = 2408
  ASSERT_EQ(smooth.size(), 2408u);
  std::vector<double> rows(4 * 1204);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = smooth[i % smooth.size()] * (1.0 + 1e-3 * (i / 1204));
  const hsize_t dims[2] = {4, 1204}, chunk[2] = {2, 1204};
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fcreate(f.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t space = H5Screate_simple(2, dims, nullptr), dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 2, chunk);
  H5Pset_shuffle(dcpl);
  H5Pset_deflate(dcpl, 1);
  const hid_t ds = H5Dcreate2(file, "x", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  for (hsize_t c = 0; c < 2; ++c) {
    const std::vector<unsigned char> b = codec::shuffle_deflate(rows.data() + c * 2 * 1204, 2 * 1204);
    const hsize_t offset[2] = {2 * c, 0};
    EXPECT_GE(H5Dwrite_chunk(ds, H5P_DEFAULT, 0, offset, b.size(), b.data()), 0);
  }
  std::vector<double> back(rows.size());
  EXPECT_GE(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data()), 0);
  H5Dclose(ds);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(file);
  EXPECT_TRUE(same_bits(back, rows));
  std::filesystem::remove(f);
}
