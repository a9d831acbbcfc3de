// Progress of a batch on stderr: a bar with rate and ETA on a terminal,
// plain lines every few seconds otherwise (logs, CI), nothing with quiet.
#pragma once
#include <chrono>
#include <cstddef>
#include <mutex>

namespace sixdof::batch {

class Progress {
 public:
  Progress(std::size_t total, std::size_t already_done, bool quiet);
  // Called by the writer after each durable flush with the stored count.
  void stored(std::size_t done, std::size_t failed);
  void finish();

 private:
  void print(bool final_line);
  std::size_t total_, start_done_, done_ = 0, failed_ = 0;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::mutex mutex_;
};

}  // namespace sixdof::batch
