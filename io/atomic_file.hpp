// Files written whole or not at all: the data go to "<file>.tmp" in the same
// directory, are fsync'ed, then renamed over <file>. On any failure the
// temporary is removed and IoError is thrown naming the file, the step and
// the OS error ("No space left on device"); the final name never holds a
// partial file and a pre-existing file under it is left untouched. Parent
// directories are not created.
#pragma once
#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace sixdof::io {

// Thrown when the file system refuses an operation; what() names the file,
// the operation and the OS (or HDF5) error.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thread-safe strerror(err).
std::string errno_text(int err);

// Writes all `size` bytes (retrying partial writes and EINTR); throws
// IoError "<api>: write to <name_for_errors> failed: <strerror>".
void write_all_to_fd(int fd, const void* data, std::size_t size, const std::string& api,
                     const std::string& name_for_errors);

// The protocol: create "<file>.tmp", let `body` write to its fd
// (`description` names the temporary and the target for error messages),
// fsync, close, rename over `file`, fsync the directory (best effort).
// Failures throw IoError prefixed with "<api>: "; exceptions from `body` are
// rethrown unchanged (after the temporary is removed).
void write_atomically(const std::filesystem::path& file, const std::string& api,
                      const std::function<void(int fd, const std::string& description)>& body);

// write_atomically for an in-memory file image.
void write_file_atomically(const std::filesystem::path& file, const void* data, std::size_t size,
                           const std::string& api);
inline void write_file_atomically(const std::filesystem::path& file, const std::string& text,
                                  const std::string& api) {
  write_file_atomically(file, text.data(), text.size(), api);
}

// fsync of the directory holding `file`, so that a rename into it survives a
// crash; file systems that refuse directory fsync are not an error.
void fsync_directory_best_effort(const std::filesystem::path& file);

}  // namespace sixdof::io
