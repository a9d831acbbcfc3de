// The shared I/O layer (io/): CSV fields and records, shortest round-trip
// numbers, files written through a temporary and a rename.
#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"

namespace fs = std::filesystem;
using namespace sixdof;

TEST(IoCsv, FieldsQuoteOnlyWhenNeededAndSplitBack) {
  EXPECT_EQ(io::csv_field("plain text"), "plain text");
  EXPECT_EQ(io::csv_field("a, \"b\""), "\"a, \"\"b\"\"\"");
  EXPECT_EQ(io::csv_field("two\nlines"), "\"two\nlines\"");
  const std::vector<std::string> fields = {"", "x", "a, \"b\"", "\"\"", "end,"};
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + io::csv_field(fields[i]);
  EXPECT_EQ(io::split_csv_record(line), fields);
  EXPECT_EQ(io::split_csv_record("a,b\r"), (std::vector<std::string>{"a", "b"}));  // CRLF files
}

TEST(IoCsv, ShortestNumberReadsBackBitForBit) {
  EXPECT_EQ(io::shortest_number(0.1), "0.1");
  EXPECT_EQ(io::shortest_number(-0.0), "-0");
  EXPECT_EQ(io::shortest_number(std::numeric_limits<double>::infinity()), "inf");
  std::mt19937_64 g(20);
  for (int i = 0; i < 100000; ++i) {
    std::uint64_t bits = g();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isnan(v)) continue;
    const double back = std::strtod(io::shortest_number(v).c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << io::shortest_number(v);
  }
}

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sixdof_io_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string slurp(const fs::path& f) {
  std::ostringstream o;
  o << std::ifstream(f).rdbuf();
  return o.str();
}
}  // namespace

TEST(IoAtomicFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const fs::path d = scratch("replace");
  std::ofstream(d / "t.csv") << "old\n";
  io::write_file_atomically(d / "t.csv", std::string("new\n"), "test");
  EXPECT_EQ(slurp(d / "t.csv"), "new\n");
  EXPECT_FALSE(fs::exists(d / "t.csv.tmp"));
}

TEST(IoAtomicFile, FailureIsOneErrorNamingTheFileAndKeepsTheOldOne) {
  const fs::path d = scratch("fail");
  std::ofstream(d / "t.csv") << "old\n";
  try {
    io::write_atomically(d / "t.csv", "test", [](int, const std::string&) { throw io::IoError("body failed"); });
    FAIL() << "no exception";
  } catch (const io::IoError& e) {
    EXPECT_STREQ(e.what(), "body failed");  // the body's exception, unchanged
  }
  EXPECT_EQ(slurp(d / "t.csv"), "old\n");
  EXPECT_FALSE(fs::exists(d / "t.csv.tmp"));
  try {
    io::write_file_atomically(d / "missing" / "t.csv", std::string("x"), "test");
    FAIL() << "no exception";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find((d / "missing" / "t.csv").string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

TEST(IoAtomicFile, FullDiskIsNamedByTheOsReason) {
  const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  if (fd < 0) GTEST_SKIP() << "no /dev/full";
  try {
    io::write_all_to_fd(fd, "abc", 3, "test", "'/dev/full'");
    FAIL() << "no exception";
  } catch (const io::IoError& e) {
    EXPECT_EQ(std::string(e.what()), "test: write to '/dev/full' failed: No space left on device");
  }
  ::close(fd);
}
