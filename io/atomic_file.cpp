#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace sixdof::io {
namespace {

std::string temp_error_message(const std::string& operation, const std::filesystem::path& tmp,
                               const std::filesystem::path& file, int err) {
  return operation + " '" + tmp.string() + "' (temporary for '" + file.string() + "'): " + errno_text(err);
}

void close_quietly(int fd) {
  if (fd >= 0) ::close(fd);
}

}  // namespace

std::string errno_text(int err) { return std::system_category().message(err); }

void write_all_to_fd(int fd, const void* data, std::size_t size, const std::string& api,
                     const std::string& name_for_errors) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      throw IoError(api + ": write to " + name_for_errors + " failed: " + errno_text(err));
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

void fsync_directory_best_effort(const std::filesystem::path& file) {
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) return;
  (void)::fsync(dfd);
  ::close(dfd);
}

void write_atomically(const std::filesystem::path& file, const std::string& api,
                      const std::function<void(int fd, const std::string& description)>& body) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";  // same directory, so rename() is atomic
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    throw IoError(temp_error_message(api + ": cannot create", tmp, file, err));
  }
  auto discard = [&](int err, const std::string& what) {
    close_quietly(fd);
    ::unlink(tmp.c_str());
    throw IoError(temp_error_message(api + ": " + what, tmp, file, err));
  };
  try {
    // Appended piece by piece: "'" + std::string trips GCC 12's false -Wrestrict.
    std::string desc(1, '\'');
    desc += tmp.string();
    desc += "' (temporary for '";
    desc += file.string();
    desc += "')";
    body(fd, desc);
  } catch (...) {
    close_quietly(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  // fsync before rename: after a crash the final name holds either the old
  // file or the complete new one. EINVAL/EROFS: the file system has no
  // notion of syncing (e.g. some pseudo file systems); nothing to report.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) discard(errno, "cannot fsync");
  if (::close(fd) != 0) {  // NFS and friends report deferred write errors here
    const int err = errno;
    fd = -1;
    discard(err, "cannot close");
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw IoError(api + ": cannot rename '" + tmp.string() + "' to '" + file.string() + "': " + errno_text(err));
  }
  fsync_directory_best_effort(file);
}

void write_file_atomically(const std::filesystem::path& file, const void* data, std::size_t size,
                           const std::string& api) {
  write_atomically(file, api, [&](int fd, const std::string& desc) { write_all_to_fd(fd, data, size, api, desc); });
}

}  // namespace sixdof::io
