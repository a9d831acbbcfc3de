#include "batch/store_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "batch/store_types.hpp"

namespace sixdof::batch {

StoreLock::StoreLock(const std::filesystem::path& store_file) : file_(store_file.string() + ".lock") {
  for (;;) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0)
      throw StoreError(store_file.string() + ": cannot create the lock " + file_.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char pid[32] = {};
      [[maybe_unused]] const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw StoreError(store_file.string() + ": in use by another sixdof process" +
                         (pid[0] ? " (pid " + std::string(pid) + ")" : std::string()) +
                         "; wait for it to finish, or stop it and run again with --resume");
      throw StoreError(store_file.string() + ": cannot lock " + file_.string() + ": " + std::strerror(err));
    }
    // The holder before us may have removed the lock file after we opened
    // it: then we hold a lock on a file nobody else sees, and try again.
    struct stat held {}, named {};
    if (::fstat(fd_, &held) == 0 && ::stat(file_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(fd_);
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd_, pid.data(), pid.size(), 0);
  }
}

StoreLock::~StoreLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still held: a waiting process then retries on a new file
  ::close(fd_);
}

}  // namespace sixdof::batch
