// Shared by the fuzz targets: the readers under test take file paths, so each
// input is written to one scratch file per process (in $TMPDIR, default /tmp;
// scripts/fuzz.sh points it at /dev/shm when that exists).
//
// What counts as a finding: any sanitizer report, a crash, a hang or
// out-of-memory (libFuzzer's own limits), and also an exception that is not
// the reader's typed error (its message would not name the file and the
// problem): expect_typed() aborts on those.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>

namespace sixdof::fuzz {

inline std::filesystem::path scratch(const std::string& name) {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path dir = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                                    ("sixdof-fuzz-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

inline void write_file(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream o(file, std::ios::binary | std::ios::trunc);
  o.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// Runs f; the reader's typed errors Expected... (and types derived from
// them) are the designed outcome for bad input, anything else is a finding.
template <class... Expected, class F>
void expect_typed(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    if ((dynamic_cast<const Expected*>(&e) || ...)) return;
    std::fprintf(stderr, "untyped exception %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
}

}  // namespace sixdof::fuzz
