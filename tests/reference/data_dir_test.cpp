// Data-directory resolution: --data, then $SIXDOF_DATA, then the default;
// errors name the path and where it came from.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <unistd.h>

#include "reference/data_dir.hpp"

namespace fs = std::filesystem;
using namespace sixdof::reference;

namespace {

// Temporary tree: good/atmospheric, bare/ (no atmospheric), a plain file.
// Saves and restores $SIXDOF_DATA.
class ReferenceDataDir : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sixdof_datadir_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "good" / "atmospheric");
    fs::create_directories(root_ / "other" / "atmospheric");
    fs::create_directories(root_ / "bare");
    std::FILE* f = std::fopen((root_ / "file").c_str(), "w");
    std::fclose(f);
    if (const char* v = std::getenv("SIXDOF_DATA")) saved_ = v;
    ::unsetenv("SIXDOF_DATA");
  }
  void TearDown() override {
    if (saved_)
      ::setenv("SIXDOF_DATA", saved_->c_str(), 1);
    else
      ::unsetenv("SIXDOF_DATA");
    fs::remove_all(root_);
  }
  std::string p(const char* leaf) const { return (root_ / leaf).string(); }

  // Message of the DataDirError thrown, or "" if none.
  static std::string error_of(std::optional<std::string> cli, const char* def,
                              DataDirSource* source = nullptr) {
    try {
      resolve_data_dir(cli, def);
    } catch (const DataDirError& e) {
      if (source) *source = e.source();
      return e.what();
    }
    return {};
  }

  fs::path root_;
  std::optional<std::string> saved_;
};

}  // namespace

TEST_F(ReferenceDataDir, OrderIsCliThenEnvThenDefault) {
  const std::string good = p("good"), other = p("other");
  EXPECT_EQ(resolve_data_dir(std::nullopt, good.c_str()), fs::path(good));
  ::setenv("SIXDOF_DATA", other.c_str(), 1);
  EXPECT_EQ(resolve_data_dir(std::nullopt, good.c_str()), fs::path(other));
  EXPECT_EQ(resolve_data_dir(good, other.c_str()), fs::path(good));
}

TEST_F(ReferenceDataDir, EmptyEnvironmentCountsAsUnset) {
  ::setenv("SIXDOF_DATA", "", 1);
  const std::string good = p("good");
  EXPECT_EQ(resolve_data_dir(std::nullopt, good.c_str()), fs::path(good));
}

TEST_F(ReferenceDataDir, ChosenSourceDoesNotFallThrough) {
  // A bad --data is an error even though the default would be fine.
  const std::string good = p("good"), missing = p("missing");
  DataDirSource src{};
  const std::string msg = error_of(missing, good.c_str(), &src);
  EXPECT_EQ(src, DataDirSource::CommandLine);
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
  EXPECT_NE(msg.find("(from --data)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
}

TEST_F(ReferenceDataDir, ErrorsNameThePathAndSource) {
  const std::string good = p("good"), bare = p("bare"), file = p("file"), missing = p("missing");
  DataDirSource src{};

  ::setenv("SIXDOF_DATA", bare.c_str(), 1);
  std::string msg = error_of(std::nullopt, good.c_str(), &src);
  EXPECT_EQ(src, DataDirSource::Environment);
  EXPECT_NE(msg.find(bare), std::string::npos) << msg;
  EXPECT_NE(msg.find("(from SIXDOF_DATA)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("atmospheric/"), std::string::npos) << msg;
  ::unsetenv("SIXDOF_DATA");

  msg = error_of(std::nullopt, missing.c_str(), &src);
  EXPECT_EQ(src, DataDirSource::Default);
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
  EXPECT_NE(msg.find("(from default)"), std::string::npos) << msg;

  msg = error_of(file, nullptr);
  EXPECT_NE(msg.find("is not a directory"), std::string::npos) << msg;

  msg = error_of(std::string(), good.c_str());
  EXPECT_NE(msg.find("empty path (from --data)"), std::string::npos) << msg;

  msg = error_of(std::nullopt, nullptr);
  EXPECT_NE(msg.find("SIXDOF_DATA unset"), std::string::npos) << msg;
}

TEST_F(ReferenceDataDir, RealDataDirectoryResolves) {
  EXPECT_EQ(resolve_data_dir(std::nullopt, SIXDOF_TEST_DATA_DIR), fs::path(SIXDOF_TEST_DATA_DIR));
}
