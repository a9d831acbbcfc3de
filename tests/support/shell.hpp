// Shared by the tests that run programs: a shell command's exit code and its
// standard output and error together, the sixdof executable by its path, and
// a file's whole text, a fresh scratch directory.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace sixdof::test {

struct Outcome {
  int exit_code;       // -1 when the command did not exit normally
  std::string output;  // stdout and stderr together
};

inline Outcome run_shell(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  EXPECT_NE(p, nullptr) << cmd;
  Outcome o{-1, {}};
  if (!p) return o;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) o.output += buf.data();
  const int status = pclose(p);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

// `sixdof <args>` (the executable this test binary was built with).
inline Outcome run_cli(const std::string& args) { return run_shell(std::string(SIXDOF_BINARY) + " " + args); }

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// An empty directory of this test process under the temp directory
// (sixdof_<tag>_<pid>), emptied if it was left from an earlier run.
inline std::filesystem::path fresh_temp_dir(const std::string& tag) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sixdof_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sixdof::test
