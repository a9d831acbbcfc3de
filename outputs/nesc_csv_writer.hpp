// NESC-style CSV writer for a recorded TimeHistory, plus the error type of
// every writer in outputs/.
//
// File layout (matches the published NESC check-case CSVs):
//   time,<names[0]>,<names[1]>,...
//   <t0>,<v00>,<v10>,...
// one row per sample, '\n' line ends, no quoting. Every number is printed
// with std::to_chars' shortest round-trip form, so strtod() gives back the
// identical double (including -0, subnormals, inf and nan).
//
// Written atomically through io::write_atomically (io/atomic_file.hpp).
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/recording/time_history.hpp"
#include "io/atomic_file.hpp"

namespace sixdof {

// Thrown by every writer/reader in outputs/ when the file system refuses an
// operation. what() names the file, the operation and the OS/HDF5 error.
using OutputError = io::IoError;

// Write `th` as a NESC CSV to `file` (atomically, see above).
// Throws std::invalid_argument if `th` is inconsistent (a column length
// differs from time_s, names/columns counts differ, or a name is empty or
// contains ',', '"', CR or LF); throws OutputError on any I/O failure.
void write_nesc_csv(const std::filesystem::path& file, const TimeHistory& th);

namespace detail {

// Checks the shape of a TimeHistory; throws std::invalid_argument naming
// `what_for` (e.g. the target file) on the first inconsistency.
void validate_time_history(const TimeHistory& th, const std::string& what_for);

// Writes the CSV text of `th` to an already-open file descriptor, without
// the temp/rename protocol. Throws OutputError "write_nesc_csv: write to
// <name_for_errors> failed: <strerror(errno)>" if a write fails. Exposed so
// that tests can aim it at /dev/full (ENOSPC on every write), which the
// path API cannot reach.
void write_nesc_csv_to_fd(int fd, const TimeHistory& th, const std::string& name_for_errors);

}  // namespace detail
}  // namespace sixdof
