// Tests for outputs/hdf5_store: bit-exact round trip (values, names, order,
// units, root attributes), compression, atomic replacement and the failure
// modes. Uses only the public API (HDF5 is a private dependency).
#include "outputs/hdf5_store.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sixdof::OutputError;
using sixdof::RootAttributes;
using sixdof::TimeHistory;

namespace {

class H5ScratchDir {
 public:
  H5ScratchDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("sixdof_h5_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~H5ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::uint64_t h5bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

double from_bits(std::uint64_t u) {
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Several chunks (> 16384 samples), awkward values and NaNs with payloads
// and sign (a CSV cannot carry those; HDF5 must).
TimeHistory make_h5_history(std::size_t rows) {
  TimeHistory th;
  th.names = {"altitudeMsl_ft", "eulerAngle_deg_Yaw", "bodyAngularRateWrtEi_deg_s_Roll", "random_nd"};
  th.units = {"ft", "deg", "deg_s", ""};
  th.columns.assign(th.names.size(), {});
  const std::vector<double> special = {
      -0.0,
      std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(),
      from_bits(0x7ff8000000000123ULL),  // quiet NaN with payload
      from_bits(0xfff0000000000001ULL),  // negative signalling-pattern NaN
      0.1,
      1.0 / 3.0};
  std::mt19937_64 rng(42);
  for (std::size_t i = 0; i < rows; ++i) {
    th.time_s.push_back(0.01 * static_cast<double>(i));
    th.columns[0].push_back(30000.0 - 0.5 * 32.17 * std::pow(0.01 * static_cast<double>(i), 2));
    th.columns[1].push_back(i < special.size() ? special[i] : std::fmod(7.3 * static_cast<double>(i), 360.0) - 180.0);
    th.columns[2].push_back(i < special.size() ? special[special.size() - 1 - i] : 1e-3 * std::sin(0.001 * i));
    th.columns[3].push_back(from_bits(rng()));  // any bit pattern at all
  }
  return th;
}

void expect_same_history(const TimeHistory& a, const TimeHistory& b) {
  ASSERT_EQ(a.names, b.names);
  ASSERT_EQ(a.units, b.units);
  ASSERT_EQ(a.time_s.size(), b.time_s.size());
  ASSERT_EQ(a.columns.size(), b.columns.size());
  for (std::size_t i = 0; i < a.time_s.size(); ++i) ASSERT_EQ(h5bits(a.time_s[i]), h5bits(b.time_s[i])) << i;
  for (std::size_t k = 0; k < a.columns.size(); ++k) {
    ASSERT_EQ(a.columns[k].size(), b.columns[k].size());
    for (std::size_t i = 0; i < a.columns[k].size(); ++i)
      ASSERT_EQ(h5bits(a.columns[k][i]), h5bits(b.columns[k][i])) << a.names[k] << " row " << i;
  }
}

RootAttributes sample_root_attributes() {
  std::string toml = "# scenario\nid = \"atmos-09\"\ntitle = \"Eastward cannonball\"\n";
  while (toml.size() < 100 * 1024) toml += "# padding line to push the attribute past 64 KiB\n";
  return {{"case_id", "atmos-09"},
          {"sixdof_version", "0.1.0"},
          {"scenario_toml", toml},
          {"integrator", "rk4"},
          {"step_s", "0.001"},
          {"data_dir", "/work/shared/nesc"},
          {"note_utf8", "\xce\x94t = 0.01 s, \xcf\x89 = 7.292115e-5 rad/s"},
          {"empty_value", ""}};
}

class FsizeLimit {
 public:
  explicit FsizeLimit(rlim_t bytes) {
    ok_ = ::getrlimit(RLIMIT_FSIZE, &old_) == 0;
    if (!ok_) return;
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    ok_ = ::setrlimit(RLIMIT_FSIZE, &lim) == 0;
  }
  ~FsizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  bool ok() const { return ok_; }

 private:
  bool ok_ = false;
  rlimit old_{};
  void (*old_handler_)(int) = SIG_DFL;
};

TimeHistory tiny_history() {
  TimeHistory th;
  th.names = {"x_ft"};
  th.units = {"ft"};
  th.time_s = {0.0, 0.1};
  th.columns = {{1.0, 2.0}};
  return th;
}

}  // namespace

TEST(Hdf5Store, RoundTripIsBitExactWithUnitsAndOrder) {
  H5ScratchDir dir;
  const TimeHistory th = make_h5_history(40000);
  const fs::path file = dir.path() / "atmos-09.h5";
  sixdof::write_time_history_h5(file, th, sample_root_attributes());
  EXPECT_FALSE(fs::exists(dir.path() / "atmos-09.h5.tmp"));
  const TimeHistory back = sixdof::read_time_history_h5(file);
  expect_same_history(th, back);
}

TEST(Hdf5Store, RootAttributesRoundTripInOrder) {
  H5ScratchDir dir;
  const fs::path file = dir.path() / "attrs.h5";
  const RootAttributes attrs = sample_root_attributes();
  sixdof::write_time_history_h5(file, tiny_history(), attrs);
  const RootAttributes back = sixdof::read_root_attributes_h5(file);
  ASSERT_EQ(back.size(), attrs.size());
  for (std::size_t i = 0; i < attrs.size(); ++i) {
    EXPECT_EQ(back[i].first, attrs[i].first);
    EXPECT_EQ(back[i].second, attrs[i].second) << attrs[i].first;
  }
}

TEST(Hdf5Store, TimeUnitsAndMissingUnits) {
  H5ScratchDir dir;
  TimeHistory th = tiny_history();
  th.units.clear();  // allowed: every signal then gets units ""
  const fs::path file = dir.path() / "nounits.h5";
  sixdof::write_time_history_h5(file, th, {});
  const TimeHistory back = sixdof::read_time_history_h5(file);
  ASSERT_EQ(back.units.size(), 1u);
  EXPECT_EQ(back.units[0], "");
  EXPECT_TRUE(sixdof::read_root_attributes_h5(file).empty());
}

TEST(Hdf5Store, EmptyHistoryRoundTrips) {
  H5ScratchDir dir;
  TimeHistory th;
  th.names = {"a_ft", "b_deg"};
  th.units = {"ft", "deg"};
  th.columns = {{}, {}};
  const fs::path file = dir.path() / "empty.h5";
  sixdof::write_time_history_h5(file, th, {{"case_id", "none"}});
  expect_same_history(th, sixdof::read_time_history_h5(file));
}

TEST(Hdf5Store, DatasetsAreCompressed) {
  // Shuffle + deflate: 200 000 slowly varying doubles (1.6 MB raw per
  // signal) must shrink far below their raw size.
  H5ScratchDir dir;
  TimeHistory th;
  th.names = {"const_nd", "ramp_s"};
  th.units = {"nd", "s"};
  th.columns.assign(2, {});
  for (int i = 0; i < 200000; ++i) {
    th.time_s.push_back(i);
    th.columns[0].push_back(32.174);
    th.columns[1].push_back(i * 0.5);
  }
  const fs::path file = dir.path() / "big.h5";
  sixdof::write_time_history_h5(file, th, {});
  const auto raw = static_cast<std::uintmax_t>(3 * 200000 * sizeof(double));
  EXPECT_LT(fs::file_size(file), raw / 10) << "file " << fs::file_size(file) << " bytes, raw " << raw;
  expect_same_history(th, sixdof::read_time_history_h5(file));
}

TEST(Hdf5Store, ReplacesAnExistingFile) {
  H5ScratchDir dir;
  const fs::path file = dir.path() / "r.h5";
  sixdof::write_time_history_h5(file, make_h5_history(100), {{"run", "1"}});
  const TimeHistory second = tiny_history();
  sixdof::write_time_history_h5(file, second, {{"run", "2"}});
  expect_same_history(second, sixdof::read_time_history_h5(file));
  EXPECT_EQ(sixdof::read_root_attributes_h5(file).at(0).second, "2");
}

TEST(Hdf5Store, RejectsBadInputBeforeTouchingDisk) {
  H5ScratchDir dir;
  TimeHistory th = tiny_history();
  th.names = {"time"};
  EXPECT_THROW(sixdof::write_time_history_h5(dir.path() / "a.h5", th, {}), std::invalid_argument);
  th = tiny_history();
  th.names = {"a/b"};
  EXPECT_THROW(sixdof::write_time_history_h5(dir.path() / "a.h5", th, {}), std::invalid_argument);
  th = tiny_history();
  th.columns[0].pop_back();
  EXPECT_THROW(sixdof::write_time_history_h5(dir.path() / "a.h5", th, {}), std::invalid_argument);
  EXPECT_THROW(sixdof::write_time_history_h5(dir.path() / "a.h5", tiny_history(), {{"k", "1"}, {"k", "2"}}),
               std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Hdf5Store, ParentIsARegularFileThrowsNamingFileAndOsError) {
  H5ScratchDir dir;
  const fs::path blocker = dir.path() / "x_file";
  std::ofstream(blocker) << "not a directory\n";
  const fs::path file = blocker / "out.h5";
  try {
    sixdof::write_time_history_h5(file, tiny_history(), {});
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot create"), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::strerror(ENOTDIR)), std::string::npos) << msg;
  }
}

TEST(Hdf5Store, MissingDirectoryThrows) {
  H5ScratchDir dir;
  const fs::path file = dir.path() / "nope" / "out.h5";
  try {
    sixdof::write_time_history_h5(file, tiny_history(), {});
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "nope"));
}

TEST(Hdf5Store, TargetIsADirectoryThrowsAndCleansUp) {
  H5ScratchDir dir;
  const fs::path target = dir.path() / "results";
  fs::create_directory(target);
  try {
    sixdof::write_time_history_h5(target, tiny_history(), {});
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_FALSE(fs::exists(dir.path() / "results.tmp"));
}

TEST(Hdf5Store, DevFullReportsNoSpace) {
  // The path API writes "<file>.tmp" and renames it, so it cannot target
  // /dev/full; the image it would write can be pushed through the same
  // fd-level routine, and every write to /dev/full fails with ENOSPC.
  int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  if (fd < 0) GTEST_SKIP() << "/dev/full not available: " << std::strerror(errno);
  const std::vector<unsigned char> image =
      sixdof::detail::time_history_h5_image(tiny_history(), {{"case_id", "atmos-01"}}, "/dev/full");
  ASSERT_GT(image.size(), 0u);
  try {
    sixdof::io::write_all_to_fd(fd, image.data(), image.size(), "write_time_history_h5", "'/dev/full'");
    ::close(fd);
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    ::close(fd);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/dev/full"), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::strerror(ENOSPC)), std::string::npos) << msg;
  }
}

TEST(Hdf5Store, DiskFullLeavesOldFileIntact) {
  // Disk full through the public API: RLIMIT_FSIZE below the file size
  // makes write() fail with EFBIG part-way through the temporary.
  H5ScratchDir dir;
  const fs::path file = dir.path() / "full.h5";
  sixdof::write_time_history_h5(file, tiny_history(), {{"run", "previous"}});
  const std::string before = read_text(file);
  const TimeHistory big = make_h5_history(200000);  // random column alone is ~1.6 MB, incompressible
  {
    FsizeLimit limit(256 * 1024);
    if (!limit.ok()) GTEST_SKIP() << "cannot set RLIMIT_FSIZE";
    try {
      sixdof::write_time_history_h5(file, big, {{"run", "new"}});
      FAIL() << "expected OutputError";
    } catch (const OutputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::strerror(EFBIG)), std::string::npos) << msg;
    }
  }
  EXPECT_EQ(read_text(file), before);
  EXPECT_FALSE(fs::exists(dir.path() / "full.h5.tmp"));
  EXPECT_EQ(sixdof::read_root_attributes_h5(file).at(0).second, "previous");
}

TEST(Hdf5Store, ReadingMissingOrForeignFilesThrows) {
  H5ScratchDir dir;
  const fs::path missing = dir.path() / "missing.h5";
  try {
    sixdof::read_time_history_h5(missing);
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  const fs::path csv = dir.path() / "not_hdf5.h5";
  std::ofstream(csv) << "time,x\n0,1\n";
  try {
    sixdof::read_time_history_h5(csv);
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(csv.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("opening the file"), std::string::npos) << msg;
  }
}
