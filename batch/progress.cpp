#include "batch/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace sixdof::batch {

Progress::Progress(std::size_t total, std::size_t already_done, bool quiet)
    : total_(total), start_done_(already_done), done_(already_done), quiet_(quiet), tty_(isatty(2) == 1) {
  start_ = last_print_ = std::chrono::steady_clock::now();
}

void Progress::start(std::size_t total, std::size_t already_done) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ = total;
  start_done_ = done_ = already_done;
  start_ = last_print_ = std::chrono::steady_clock::now();
}

void Progress::stored(std::size_t done, std::size_t failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = done;
  failed_ = failed;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since >= (tty_ ? 0.2 : 1.0)) {
    last_print_ = now;
    print(false);
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  print(true);
}

void Progress::phase(const char* name, std::size_t done, std::size_t total) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done == 0) phase_start_ = now;
  const bool last = done >= total;
  if (!last && done > 0 && std::chrono::duration<double>(now - last_print_).count() < (tty_ ? 0.2 : 1.0)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - phase_start_).count();
  std::fprintf(stderr, tty_ ? "\r%s %zu/%zu, %.1f s   %s" : "%s %zu/%zu, %.1f s\n%s", name, done, total, elapsed,
               tty_ && last ? "\n" : "");
  std::fflush(stderr);
}

void Progress::print(bool final_line) {
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_ - start_done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  char line[200];
  if (tty_) {
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * static_cast<double>(done_) / static_cast<double>(total_)) : width;
    std::string bar(static_cast<std::size_t>(filled), '=');
    bar.resize(width, ' ');
    std::snprintf(line, sizeof line, "\r[%s] %zu/%zu variants stored, %zu failed, %.1f/s, ETA %.0f s   ", bar.c_str(),
                  done_, total_, failed_, rate, eta);
    std::fputs(line, stderr);
    if (final_line) std::fputc('\n', stderr);
  } else {
    std::snprintf(line, sizeof line, "stored %zu/%zu variants, %zu failed, %.1f/s, ETA %.0f s\n", done_, total_, failed_,
                  rate, eta);
    std::fputs(line, stderr);
  }
  std::fflush(stderr);
}

}  // namespace sixdof::batch
