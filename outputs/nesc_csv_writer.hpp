// NESC-style CSV writer for a recorded TimeHistory, plus the error type and
// the atomic-file helpers shared by every writer in outputs/.
//
// File layout (matches the published NESC check-case CSVs):
//   time,<names[0]>,<names[1]>,...
//   <t0>,<v00>,<v10>,...
// one row per sample, '\n' line ends, no quoting. Every number is printed
// with std::to_chars' shortest round-trip form, so strtod() gives back the
// identical double (including -0, subnormals, inf and nan).
//
// Atomicity: the data go to "<file>.tmp", are fsync'ed, then renamed over
// <file>. On any failure the temporary is removed and OutputError is thrown;
// the final name is never left holding a partial file (a pre-existing file
// under that name is left untouched). Parent directories are NOT created.
#pragma once
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "core/recording/time_history.hpp"

namespace sixdof {

// Thrown by every writer/reader in outputs/ when the file system refuses an
// operation. what() names the file, the operation and the OS/HDF5 error.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Write `th` as a NESC CSV to `file` (atomically, see above).
// Throws std::invalid_argument if `th` is inconsistent (a column length
// differs from time_s, names/columns counts differ, or a name is empty or
// contains ',', '"', CR or LF); throws OutputError on any I/O failure.
void write_nesc_csv(const std::filesystem::path& file, const TimeHistory& th);

namespace detail {

// "<file>.tmp" (same directory, so rename() is atomic).
std::filesystem::path temp_path_for(const std::filesystem::path& file);

// Checks the shape of a TimeHistory; throws std::invalid_argument naming
// `what_for` (e.g. the target file) on the first inconsistency.
void validate_time_history(const TimeHistory& th, const std::string& what_for);

// The atomic protocol: create "<file>.tmp", let `body` write to its fd
// (`description` names the temporary and the target for error messages),
// fsync, close, rename over `file`, fsync the directory (best effort).
// On any failure the temporary is removed and OutputError ("<api>: ...")
// naming both files and the OS error is thrown (exceptions from `body` are
// rethrown unchanged).
void write_atomically(const std::filesystem::path& file, const std::string& api,
                      const std::function<void(int fd, const std::string& description)>& body);

// Writes all `size` bytes (retrying partial writes and EINTR); throws
// OutputError "<api>: write to <name_for_errors> failed: <strerror>".
void write_all_to_fd(int fd, const void* data, std::size_t size, const std::string& api,
                     const std::string& name_for_errors);

// The whole atomic protocol for an in-memory file image: create
// "<file>.tmp", write, close, fsync, rename; cleans up and throws
// OutputError (prefixed with `api`) on any failure.
void write_file_atomically(const std::filesystem::path& file, const void* data, std::size_t size,
                           const std::string& api);

// Writes the CSV text of `th` to an already-open file descriptor, without
// the temp/rename protocol. Throws OutputError "write_nesc_csv: write to
// <name_for_errors> failed: <strerror(errno)>" if a write fails. Exposed so
// that tests can aim it at /dev/full (ENOSPC on every write), which the
// path API cannot reach.
void write_nesc_csv_to_fd(int fd, const TimeHistory& th, const std::string& name_for_errors);

// Thread-safe strerror(err).
std::string errno_text(int err);

// "<operation> '<file>': <strerror(err)>"
std::string os_error_message(const std::string& operation, const std::filesystem::path& file, int err);

// "<operation> '<tmp>' (temporary for '<file>'): <strerror(err)>"
std::string temp_error_message(const std::string& operation, const std::filesystem::path& tmp,
                               const std::filesystem::path& file, int err);

}  // namespace detail
}  // namespace sixdof
