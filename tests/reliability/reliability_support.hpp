// Shared by tests/reliability: run the sixdof executable, scratch
// directories, and a data directory / catalog assembled from the real NESC
// data (symlinks, nothing copied into the repository) plus the project's own
// fixtures.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

namespace sixdof::reliability {
namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs `sixdof ARGS` (through /bin/sh, so a `prefix` such as "ulimit -f 64;"
// can shape the process).
inline Outcome run_cli(const std::string& args, const std::string& prefix = "") {
  const std::string cmd = prefix + " " + std::string(SIXDOF_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  EXPECT_NE(p, nullptr);
  Outcome o{-1, {}};
  std::array<char, 4096> buf{};
  while (p && std::fgets(buf.data(), buf.size(), p)) o.output += buf.data();
  const int status = p ? pclose(p) : -1;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

inline fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sixdof_rel_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string read_text(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

inline void write_text(const fs::path& f, const std::string& text) {
  fs::create_directories(f.parent_path());
  std::ofstream(f, std::ios::binary) << text;
}

// text with the first occurrence of `from` replaced (which must be there).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

inline int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// The user-facing contract for bad input: the exit code, exactly one error
// line, and that line names every needle (the file and the problem).
inline void expect_one_clear_error(const Outcome& o, int exit_code, std::initializer_list<std::string> needles) {
  EXPECT_EQ(o.exit_code, exit_code) << o.output;
  EXPECT_EQ(count(o.output, "error: "), 1) << o.output;
  for (const std::string& n : needles) EXPECT_NE(o.output.find(n), std::string::npos) << "missing '" << n << "' in:\n" << o.output;
}

inline const fs::path kData = SIXDOF_TEST_DATA_DIR;
inline const fs::path kCases = SIXDOF_TEST_CASES_DIR;
inline const fs::path kFixtures = SIXDOF_TEST_FIXTURES_DIR;

// A data directory whose models/ holds the NESC model folders (symlinked) and
// the reliability fixture models under models/reliability/.
inline fs::path data_dir_with_fixtures(const fs::path& root) {
  const fs::path d = root / "data";
  fs::create_directories(d / "models");
  for (const auto& e : fs::directory_iterator(kData))
    if (e.path().filename() != "models") fs::create_symlink(e.path(), d / e.path().filename());
  for (const auto& e : fs::directory_iterator(kData / "models")) fs::create_symlink(e.path(), d / "models" / e.path().filename());
  fs::create_symlink(kFixtures / "reliability", d / "models" / "reliability");
  return d;
}

// A case file made from reference/cases/<from>.toml with a new id (and file
// name), no NESC reference folder and, if given, another aero model.
inline void derived_case(const fs::path& catalog, const std::string& from, const std::string& id,
                         const std::string& aero_model = "") {
  std::string t = read_text(kCases / (from + ".toml"));
  t = replaced(t, "id = \"" + from + "\"", "id = \"" + id + "\"");
  const auto nf = t.find("nesc_folder = ");
  if (nf != std::string::npos) t.erase(nf, t.find('\n', nf) - nf + 1);
  if (!aero_model.empty()) {
    const auto a = t.find("aero = \"");
    t.replace(a, t.find('\n', a) - a, "aero = \"" + aero_model + "\"");
  }
  write_text(catalog / (id + ".toml"), t);
}

}  // namespace sixdof::reliability
