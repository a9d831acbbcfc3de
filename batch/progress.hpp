// Progress of a batch on stderr: a bar with rate and ETA on a terminal,
// plain lines every few seconds otherwise (logs, CI), nothing with quiet.
// Every phase is shown (variants, statistics and summaries, the store's
// assembly), each with its own count.
#pragma once
#include <chrono>
#include <cstddef>
#include <mutex>

namespace sixdof::batch {

class Progress {
 public:
  Progress(std::size_t total, std::size_t already_done, bool quiet);
  // Starts the variant count again (once a store says how many are done).
  void start(std::size_t total, std::size_t already_done);
  // Called by the writer after each durable flush with the stored count.
  void stored(std::size_t done, std::size_t failed);
  void finish();
  // A phase after the variants: "<name> k/n" as it goes, a final line at k == n.
  void phase(const char* name, std::size_t done, std::size_t total);

 private:
  void print(bool final_line);
  std::size_t total_, start_done_, done_ = 0, failed_ = 0;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_print_, phase_start_;
  std::mutex mutex_;
};

}  // namespace sixdof::batch
