#include "outputs/nesc_csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <functional>
#include <system_error>

namespace sixdof {
namespace detail {

std::string errno_text(int err) { return std::system_category().message(err); }  // thread-safe strerror

std::string os_error_message(const std::string& operation, const std::filesystem::path& file, int err) {
  return operation + " '" + file.string() + "': " + errno_text(err);
}

std::string temp_error_message(const std::string& operation, const std::filesystem::path& tmp,
                               const std::filesystem::path& file, int err) {
  return operation + " '" + tmp.string() + "' (temporary for '" + file.string() + "'): " + errno_text(err);
}

std::filesystem::path temp_path_for(const std::filesystem::path& file) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  return tmp;
}

void validate_time_history(const TimeHistory& th, const std::string& what_for) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("invalid time history for '" + what_for + "': " + why);
  };
  if (th.names.size() != th.columns.size())
    fail(std::to_string(th.names.size()) + " names but " + std::to_string(th.columns.size()) + " columns");
  if (!th.units.empty() && th.units.size() != th.names.size())
    fail(std::to_string(th.units.size()) + " units for " + std::to_string(th.names.size()) + " names");
  for (std::size_t k = 0; k < th.columns.size(); ++k) {
    if (th.columns[k].size() != th.time_s.size())
      fail("column '" + th.names[k] + "' has " + std::to_string(th.columns[k].size()) + " samples, time has " +
           std::to_string(th.time_s.size()));
    const std::string& n = th.names[k];
    if (n.empty()) fail("column " + std::to_string(k) + " has an empty name");
    if (n.find_first_of(",\"\r\n") != std::string::npos) fail("column name '" + n + "' contains , \" CR or LF");
  }
}

void write_all_to_fd(int fd, const void* data, std::size_t size, const std::string& api,
                     const std::string& name_for_errors) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      throw OutputError(api + ": write to " + name_for_errors + " failed: " + errno_text(err));
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

namespace {

void close_quietly(int fd) {
  if (fd >= 0) ::close(fd);
}

void fsync_directory_best_effort(const std::filesystem::path& file) {
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) return;
  (void)::fsync(dfd);  // some file systems refuse directory fsync; not an error for us
  ::close(dfd);
}

// Appends the shortest round-trip text of v.
void append_double(std::string& out, double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  // 64 chars always suffice for a double; to_chars cannot fail here.
  out.append(buf, res.ptr);
}

class FdWriter {
 public:
  FdWriter(int fd, const std::string& name) : fd_(fd), name_(name) { buf_.reserve(kFlushAt + 4096); }
  std::string& buffer() { return buf_; }
  void maybe_flush() {
    if (buf_.size() >= kFlushAt) flush();
  }
  void flush() {
    write_all_to_fd(fd_, buf_.data(), buf_.size(), "write_nesc_csv", name_);
    buf_.clear();
  }

 private:
  static constexpr std::size_t kFlushAt = 1 << 20;
  int fd_;
  std::string name_;
  std::string buf_;
};

}  // namespace

void write_nesc_csv_to_fd(int fd, const TimeHistory& th, const std::string& name_for_errors) {
  FdWriter w(fd, name_for_errors);
  std::string& b = w.buffer();
  b += "time";
  for (const auto& n : th.names) {
    b += ',';
    b += n;
  }
  b += '\n';
  const std::size_t rows = th.time_s.size();
  for (std::size_t i = 0; i < rows; ++i) {
    append_double(b, th.time_s[i]);
    for (const auto& col : th.columns) {
      b += ',';
      append_double(b, col[i]);
    }
    b += '\n';
    w.maybe_flush();
  }
  w.flush();
}

void write_atomically(const std::filesystem::path& file, const std::string& api,
                      const std::function<void(int fd, const std::string& description)>& body) {
  const std::filesystem::path tmp = temp_path_for(file);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    throw OutputError(temp_error_message(api + ": cannot create", tmp, file, err));
  }
  auto discard = [&](int err, const std::string& what) {
    close_quietly(fd);
    ::unlink(tmp.c_str());
    throw OutputError(temp_error_message(api + ": " + what, tmp, file, err));
  };
  try {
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
    throw OutputError(api + ": cannot rename '" + tmp.string() + "' to '" + file.string() + "': " + errno_text(err));
  }
  fsync_directory_best_effort(file);
}

void write_file_atomically(const std::filesystem::path& file, const void* data, std::size_t size,
                           const std::string& api) {
  write_atomically(file, api, [&](int fd, const std::string& desc) { write_all_to_fd(fd, data, size, api, desc); });
}

}  // namespace detail

void write_nesc_csv(const std::filesystem::path& file, const TimeHistory& th) {
  detail::validate_time_history(th, file.string());
  detail::write_atomically(file, "write_nesc_csv",
                           [&](int fd, const std::string& desc) { detail::write_nesc_csv_to_fd(fd, th, desc); });
}

}  // namespace sixdof
