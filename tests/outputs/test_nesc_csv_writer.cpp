// Tests for outputs/nesc_csv_writer: exact round trip, atomic replacement,
// and the failure modes (missing / non-directory parent, target is a
// directory, disk full via /dev/full and via RLIMIT_FSIZE).
#include "outputs/nesc_csv_writer.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sixdof::OutputError;
using sixdof::TimeHistory;

namespace {

class ScratchDir {
 public:
  ScratchDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("sixdof_csv_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    if (ch == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

// Values that break naive printing: non-terminating binary fractions,
// extremes, subnormals, signed zero, the 2^53 boundary, inf, nan.
std::vector<double> awkward_values() {
  const double inf = std::numeric_limits<double>::infinity();
  return {0.1,
          1.0 / 3.0,
          -0.0,
          0.0,
          std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::min(),
          std::numeric_limits<double>::max(),
          -std::numeric_limits<double>::lowest() / 3.0,
          3.141592653589793,
          9007199254740993.0,  // rounds to 2^53
          9007199254740994.0,
          2.0955646325459316E7,
          1528.1098290457676,
          0.009999999776482582,
          6.718855644083851E-19,
          1e-300,
          123456789012345680000.0,
          inf,
          -inf,
          std::numeric_limits<double>::quiet_NaN()};
}

TimeHistory make_history(std::size_t random_rows) {
  TimeHistory th;
  th.names = {"altitudeMsl_ft", "eulerAngle_deg_Yaw", "random_nd"};
  th.units = {"ft", "deg", "nd"};
  th.columns.assign(3, {});
  std::vector<double> aw = awkward_values();
  std::mt19937_64 rng(20150101);
  const std::size_t rows = aw.size() + random_rows;
  for (std::size_t i = 0; i < rows; ++i) {
    th.time_s.push_back(0.1 * static_cast<double>(i));
    th.columns[0].push_back(i < aw.size() ? aw[i] : 30000.0 - 0.5 * 32.17 * 0.01 * static_cast<double>(i * i));
    th.columns[1].push_back(i < aw.size() ? aw[aw.size() - 1 - i] : std::sin(0.37 * static_cast<double>(i)) * 180.0);
    double r;
    do {  // random bit patterns, every finite double is fair game
      std::uint64_t u = rng();
      std::memcpy(&r, &u, sizeof r);
    } while (!std::isfinite(r));
    th.columns[2].push_back(i < aw.size() ? aw[(i * 7) % aw.size()] : r);
  }
  return th;
}

// Parses the CSV back with strtod and requires every token to be consumed.
TimeHistory parse_csv(const std::string& text) {
  TimeHistory th;
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  std::vector<std::string> lines = split(text.substr(0, text.size() - 1), '\n');
  std::vector<std::string> header = split(lines.at(0), ',');
  EXPECT_EQ(header.at(0), "time");
  th.names.assign(header.begin() + 1, header.end());
  th.columns.assign(th.names.size(), {});
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> tok = split(lines[i], ',');
    EXPECT_EQ(tok.size(), header.size()) << "row " << i;
    for (std::size_t k = 0; k < tok.size(); ++k) {
      char* end = nullptr;
      errno = 0;
      double v = std::strtod(tok[k].c_str(), &end);
      EXPECT_EQ(*end, '\0') << "token '" << tok[k] << "' row " << i;
      if (k == 0)
        th.time_s.push_back(v);
      else
        th.columns[k - 1].push_back(v);
    }
  }
  return th;
}

// Restores RLIMIT_FSIZE and SIGXFSZ even when an assertion fails.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ok_ = ::getrlimit(RLIMIT_FSIZE, &old_) == 0;
    if (!ok_) return;
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);  // get EFBIG instead of being killed
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    ok_ = ::setrlimit(RLIMIT_FSIZE, &lim) == 0;
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  bool ok() const { return ok_; }

 private:
  bool ok_ = false;
  rlimit old_{};
  void (*old_handler_)(int) = SIG_DFL;
};

}  // namespace

TEST(NescCsvWriter, RoundTripIsBitExact) {
  ScratchDir dir;
  const TimeHistory th = make_history(5000);
  const fs::path file = dir.path() / "Atmos_01_sim_sixdof.csv";
  sixdof::write_nesc_csv(file, th);
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir.path() / "Atmos_01_sim_sixdof.csv.tmp"));

  const std::string text = slurp(file);
  EXPECT_EQ(text.substr(0, text.find('\n')), "time,altitudeMsl_ft,eulerAngle_deg_Yaw,random_nd");
  const TimeHistory back = parse_csv(text);
  ASSERT_EQ(back.names, th.names);
  ASSERT_EQ(back.time_s.size(), th.time_s.size());
  for (std::size_t i = 0; i < th.time_s.size(); ++i) {
    ASSERT_EQ(bits(back.time_s[i]), bits(th.time_s[i])) << "time row " << i;
    for (std::size_t k = 0; k < th.columns.size(); ++k)
      ASSERT_EQ(bits(back.columns[k][i]), bits(th.columns[k][i]))
          << th.names[k] << " row " << i << ": wrote " << th.columns[k][i] << " read " << back.columns[k][i];
  }
}

TEST(NescCsvWriter, ShortestFormIsUsed) {
  ScratchDir dir;
  TimeHistory th;
  th.names = {"x_ft"};
  th.units = {"ft"};
  th.time_s = {0.0, 0.1, 30.0};
  th.columns = {{0.1, -0.0, 1e21}};
  sixdof::write_nesc_csv(dir.path() / "a.csv", th);
  EXPECT_EQ(slurp(dir.path() / "a.csv"), "time,x_ft\n0,0.1\n0.1,-0\n30,1e+21\n");
}

TEST(NescCsvWriter, EmptyHistoryWritesHeaderOnly) {
  ScratchDir dir;
  TimeHistory th;
  th.names = {"a_ft", "b_deg"};
  th.units = {"ft", "deg"};
  th.columns = {{}, {}};
  sixdof::write_nesc_csv(dir.path() / "e.csv", th);
  EXPECT_EQ(slurp(dir.path() / "e.csv"), "time,a_ft,b_deg\n");
}

TEST(NescCsvWriter, ReplacesAnExistingFile) {
  ScratchDir dir;
  const fs::path file = dir.path() / "out.csv";
  std::ofstream(file) << "old content that is longer than the new one, to catch missing truncation\n";
  TimeHistory th;
  th.names = {"x"};
  th.time_s = {1.0};
  th.columns = {{2.0}};
  sixdof::write_nesc_csv(file, th);
  EXPECT_EQ(slurp(file), "time,x\n1,2\n");
}

TEST(NescCsvWriter, RejectsInconsistentHistoryWithoutTouchingDisk) {
  ScratchDir dir;
  TimeHistory th;
  th.names = {"a", "b"};
  th.time_s = {0.0, 1.0};
  th.columns = {{1.0, 2.0}, {3.0}};
  EXPECT_THROW(sixdof::write_nesc_csv(dir.path() / "bad.csv", th), std::invalid_argument);
  th.columns[1] = {3.0, 4.0};
  th.names[1] = "has,comma";
  EXPECT_THROW(sixdof::write_nesc_csv(dir.path() / "bad.csv", th), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(NescCsvWriter, ParentIsARegularFileThrowsNamingThePath) {
  // Works as root too: no permission bit can make a regular file a directory.
  ScratchDir dir;
  const fs::path blocker = dir.path() / "x_file";
  std::ofstream(blocker) << "I am a file\n";
  const fs::path file = blocker / "out.csv";
  TimeHistory th;
  th.names = {"x"};
  th.time_s = {0.0};
  th.columns = {{1.0}};
  try {
    sixdof::write_nesc_csv(file, th);
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::strerror(ENOTDIR)), std::string::npos) << msg;
  }
  EXPECT_EQ(slurp(blocker), "I am a file\n");
}

TEST(NescCsvWriter, MissingDirectoryThrowsNamingThePath) {
  ScratchDir dir;
  const fs::path file = dir.path() / "no_such_dir" / "out.csv";
  TimeHistory th;
  th.names = {"x"};
  th.time_s = {0.0};
  th.columns = {{1.0}};
  try {
    sixdof::write_nesc_csv(file, th);
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::strerror(ENOENT)), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "no_such_dir"));
}

TEST(NescCsvWriter, ProcfsIsNotWritable) {
  if (!fs::exists("/proc/self")) GTEST_SKIP() << "no /proc on this system";
  const fs::path file = "/proc/sixdof_test_out.csv";
  TimeHistory th;
  th.names = {"x"};
  th.time_s = {0.0};
  th.columns = {{1.0}};
  try {
    sixdof::write_nesc_csv(file, th);
    std::error_code ec;
    fs::remove(file, ec);
    FAIL() << "expected OutputError for " << file;
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(NescCsvWriter, TargetIsADirectoryThrowsAndCleansUp) {
  // The temporary is written fine; rename() onto a directory then fails.
  ScratchDir dir;
  const fs::path target = dir.path() / "results";
  fs::create_directory(target);
  TimeHistory th;
  th.names = {"x"};
  th.time_s = {0.0};
  th.columns = {{1.0}};
  try {
    sixdof::write_nesc_csv(target, th);
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(target.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("rename"), std::string::npos) << msg;
  }
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_FALSE(fs::exists(dir.path() / "results.tmp"));
}

TEST(NescCsvWriter, DevFullReportsNoSpace) {
  // The path API always writes "<file>.tmp" and renames it, so it cannot be
  // aimed at /dev/full itself (it would create /dev/full.tmp). The fd-level
  // routine it uses can: every write to /dev/full fails with ENOSPC.
  int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  if (fd < 0) GTEST_SKIP() << "/dev/full not available: " << std::strerror(errno);
  const TimeHistory th = make_history(10);
  try {
    sixdof::detail::write_nesc_csv_to_fd(fd, th, "'/dev/full'");
    ::close(fd);
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    ::close(fd);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/dev/full"), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::strerror(ENOSPC)), std::string::npos) << msg;
  }
}

TEST(NescCsvWriter, DiskFullMidWriteLeavesOldFileIntact) {
  // Disk full through the public API: cap the process's file size
  // (RLIMIT_FSIZE) below the CSV size, so write() fails with EFBIG part-way.
  ScratchDir dir;
  const fs::path file = dir.path() / "Atmos_09_sim_sixdof.csv";
  std::ofstream(file) << "previous complete result\n";
  const TimeHistory th = make_history(20000);  // ~1.3 MB of text
  {
    FileSizeLimit limit(64 * 1024);
    if (!limit.ok()) GTEST_SKIP() << "cannot set RLIMIT_FSIZE";
    try {
      sixdof::write_nesc_csv(file, th);
      FAIL() << "expected OutputError";
    } catch (const OutputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::strerror(EFBIG)), std::string::npos) << msg;
    }
  }
  EXPECT_EQ(slurp(file), "previous complete result\n");
  EXPECT_FALSE(fs::exists(dir.path() / "Atmos_09_sim_sixdof.csv.tmp"));
}
