#include "batch/mpi_batch.hpp"

#define OMPI_SKIP_MPICXX 1  // the C API only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#include <signal.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "batch/batch_store.hpp"
#include "batch/shards.hpp"

namespace sixdof::batch::mpi {
namespace fs = std::filesystem;
namespace {

enum Tag : int { kRequest = 7101, kChunk = 7102, kResult = 7103, kDone = 7104 };

// Waits for a non-blocking operation by polling with short sleeps: a
// blocking MPI call spins, and would take a core from the computing threads.
void wait_sleeping(MPI_Request& request) {
  for (int flag = 0;;) {
    MPI_Test(&request, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

// Runs `body` on every index `next` yields, on this process's oneTBB threads.
template <class Next, class Body>
void drain(Next&& next, Body&& body) {
  const int threads = static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  tbb::parallel_for(
      0, std::max(threads, 1),
      [&](int) {
        while (const std::optional<std::size_t> i = next()) body(*i);
      },
      tbb::simple_partitioner());
}

[[noreturn]] void abort_job(int rank, const std::string& what) {
  std::cerr << "sixdof: error" << (rank > 0 ? " on rank " + std::to_string(rank) : std::string()) << ": " << what
            << "\n";
  std::cerr.flush();
  MPI_Abort(MPI_COMM_WORLD, 2);
  std::_Exit(2);  // MPI_Abort does not return
}

// Rank 0: hands out indices to itself and, from a thread, to the other ranks.
class Dispenser {
 public:
  Dispenser(std::vector<std::size_t> items, int ranks) : items_(std::move(items)), ranks_(ranks) {}

  // Up to `wanted` indices; fewer towards the end (guided self-scheduling).
  std::vector<std::uint64_t> take(std::size_t wanted) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t left = items_.size() - next_;
    const std::size_t share = std::max<std::size_t>(1, left / (2 * static_cast<std::size_t>(ranks_)));
    const std::size_t n = std::min({wanted, share, left});
    std::vector<std::uint64_t> out(items_.begin() + static_cast<long>(next_), items_.begin() + static_cast<long>(next_ + n));
    next_ += n;
    return out;
  }
  std::optional<std::size_t> next_local() {
    const auto v = take(1);
    return v.empty() ? std::nullopt : std::optional<std::size_t>(v[0]);
  }

  // Serves the other ranks until each has said it is done. `on_result`
  // receives what a rank sends with tag kResult.
  void start(std::function<void(std::vector<char>&)> on_result) {
    server_ = std::thread([this, on_result = std::move(on_result)] {
      try {
        serve(on_result);
      } catch (const std::exception& e) {
        abort_job(0, e.what());
      }
    });
  }
  void join() {
    if (server_.joinable()) server_.join();
  }

 private:
  void serve(const std::function<void(std::vector<char>&)>& on_result) {
    int done = 0;
    while (done < ranks_ - 1) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        continue;
      }
      if (st.MPI_TAG == kRequest) {
        std::uint64_t wanted = 0;
        MPI_Recv(&wanted, 1, MPI_UINT64_T, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const std::vector<std::uint64_t> chunk = take(static_cast<std::size_t>(wanted));
        MPI_Send(chunk.data(), static_cast<int>(chunk.size()), MPI_UINT64_T, st.MPI_SOURCE, kChunk, MPI_COMM_WORLD);
      } else if (st.MPI_TAG == kResult) {
        int bytes = 0;
        MPI_Get_count(&st, MPI_BYTE, &bytes);
        std::vector<char> buf(static_cast<std::size_t>(bytes));
        MPI_Recv(buf.data(), bytes, MPI_BYTE, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        on_result(buf);
      } else if (st.MPI_TAG == kDone) {
        MPI_Recv(nullptr, 0, MPI_BYTE, st.MPI_SOURCE, kDone, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        ++done;
      } else {
        throw std::runtime_error("MPI: unexpected message tag " + std::to_string(st.MPI_TAG) + " from rank " +
                                 std::to_string(st.MPI_SOURCE));
      }
    }
  }

  std::vector<std::size_t> items_;
  std::size_t next_ = 0;
  int ranks_;
  std::mutex mutex_;
  std::thread server_;
};

// Rank R > 0: asks rank 0 for indices. The next request goes out as soon
// as a chunk arrives, so the answer travels while the chunk is computed.
class Requester {
 public:
  explicit Requester(std::optional<std::size_t> limit) : limit_(limit) {}

  std::optional<std::size_t> next() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (local_.empty() && !exhausted_) {
      if (!outstanding_) ask();
      if (!outstanding_) {
        exhausted_ = true;  // the limit is reached
      } else {
        MPI_Status st;
        for (int flag = 0; !flag;) {
          MPI_Test(&reply_, &flag, &st);
          if (!flag) std::this_thread::sleep_for(std::chrono::microseconds(100));
        }
        outstanding_ = false;
        int n = 0;
        MPI_Get_count(&st, MPI_UINT64_T, &n);
        local_.insert(local_.end(), chunk_.begin(), chunk_.begin() + n);
        taken_ += static_cast<std::size_t>(n);
        if (n == 0) exhausted_ = true;
        else ask();
      }
    }
    if (local_.empty()) return std::nullopt;
    const std::size_t i = local_.front();
    local_.pop_front();
    return i;
  }
  void send_result(const std::vector<char>& bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD);
  }
  void done() { MPI_Send(nullptr, 0, MPI_BYTE, 0, kDone, MPI_COMM_WORLD); }

 private:
  // Requests up to twice the thread count (all threads busy while the next
  // answer travels), within the test limit; nothing once it is reached.
  void ask() {
    std::uint64_t wanted = 2 * tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    if (limit_) wanted = std::min<std::uint64_t>(wanted, *limit_ - taken_);
    if (wanted == 0) return;
    chunk_.resize(static_cast<std::size_t>(wanted));
    MPI_Send(&wanted, 1, MPI_UINT64_T, 0, kRequest, MPI_COMM_WORLD);
    MPI_Irecv(chunk_.data(), static_cast<int>(wanted), MPI_UINT64_T, 0, kChunk, MPI_COMM_WORLD, &reply_);
    outstanding_ = true;
  }

  std::mutex mutex_;
  std::deque<std::size_t> local_;
  std::vector<std::uint64_t> chunk_;
  MPI_Request reply_ = MPI_REQUEST_NULL;
  bool outstanding_ = false, exhausted_ = false;
  std::optional<std::size_t> limit_;
  std::size_t taken_ = 0;
};

// "Go" from rank 0 to the others (1) once the shards exist, or 0 to stop.
void broadcast_go(int& go) {
  MPI_Request r;
  MPI_Ibcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
  wait_sleeping(r);
}

// The fault-test hook (mpi_batch.hpp): how many chunks rank 1 takes before it dies.
std::optional<std::size_t> kill_rank1_after() {
  const char* k = std::getenv("SIXDOF_TEST_KILL_RANK1_AFTER");
  if (!k || !*k) return std::nullopt;
  return static_cast<std::size_t>(std::stoul(k));
}

class Coordinator final : public BatchPartition {
 public:
  Coordinator(const Session& s, fs::path store_file) : session_(s), store_file_(std::move(store_file)) {}
  void run(BatchStore& store, const std::vector<std::size_t>& pending,
           const std::function<void(std::size_t)>& run_chunk) override {
    try {  // the store's writer thread is running: an error here stops the job
      for (int r = 1; r < session_.size(); ++r) store.create_shard(shard_path(store_file_, r));
    } catch (const std::exception& e) {
      abort_job(0, e.what());
    }
    int go = 1;
    broadcast_go(go);
    dispenser_.emplace(pending, session_.size());
    dispenser_->start([](std::vector<char>&) { throw std::runtime_error("MPI: a result message in a batch"); });
    // Under the fault-test hook rank 0 only dispenses, so that what is stored when rank 1 dies is known.
    if (!kill_rank1_after()) drain([&] { return dispenser_->next_local(); }, run_chunk);
  }
  bool finish(std::optional<BatchStore>& store, std::size_t& done, std::size_t& failed) override {
    dispenser_->join();  // every rank has stored its variants and closed its shard
    absorbed_ = absorb_shards(*store, store_file_);
    done = failed = 0;
    for (VariantStatus s : store->statuses()) {
      done += s != VariantStatus::Pending;
      failed += s == VariantStatus::Failed;
    }
    return true;
  }
  std::size_t absorbed() const { return absorbed_; }

 private:
  const Session& session_;
  std::size_t absorbed_ = 0;
  fs::path store_file_;
  std::optional<Dispenser> dispenser_;
};

class Worker final : public BatchPartition {
 public:
  explicit Worker(int rank) : rank_(rank), requester_(rank == 1 ? kill_rank1_after() : std::nullopt) {}
  void run(BatchStore&, const std::vector<std::size_t>&, const std::function<void(std::size_t)>& run_chunk) override {
    drain([&] { return requester_.next(); }, run_chunk);
  }
  bool finish(std::optional<BatchStore>& store, std::size_t&, std::size_t&) override {
    store.reset();  // closed before rank 0 reads it
    if (rank_ == 1 && kill_rank1_after()) raise(SIGKILL);
    requester_.done();
    return false;
  }

 private:
  int rank_;
  Requester requester_;
};

// A case's result as bytes (doubles bit for bit).
class Bytes {
 public:
  std::vector<char> data;
  std::size_t at = 0;
  void put(const void* p, std::size_t n) { data.insert(data.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n); }
  void u64(std::uint64_t v) { put(&v, sizeof v); }
  void str(const std::string& s) {
    u64(s.size());
    put(s.data(), s.size());
  }
  void doubles(const std::vector<double>& v) {
    u64(v.size());
    put(v.data(), v.size() * sizeof(double));
  }
  void get(void* p, std::size_t n) {
    if (at + n > data.size()) throw std::runtime_error("MPI: truncated result message");
    std::memcpy(p, data.data() + at, n);
    at += n;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    get(&v, sizeof v);
    return v;
  }
  std::string str() {
    std::string s(static_cast<std::size_t>(u64()), '\0');
    get(s.data(), s.size());
    return s;
  }
  std::vector<double> doubles() {
    std::vector<double> v(static_cast<std::size_t>(u64()));
    get(v.data(), v.size() * sizeof(double));
    return v;
  }
};

std::vector<char> encode(std::size_t index, const RunResult& r) {
  Bytes b;
  b.u64(index);
  b.u64(r.ok ? 1 : 0);
  b.str(r.status);
  const TimeHistory& h = r.history;
  b.u64(h.names.size());
  for (std::size_t k = 0; k < h.names.size(); ++k) {
    b.str(h.names[k]);
    b.str(k < h.units.size() ? h.units[k] : std::string());
    b.doubles(k < h.columns.size() ? h.columns[k] : std::vector<double>{});
  }
  b.doubles(h.time_s);
  return std::move(b.data);
}

std::size_t decode(std::vector<char>& bytes, RunResult& r) {
  Bytes b;
  b.data = std::move(bytes);
  const auto index = static_cast<std::size_t>(b.u64());
  r.ok = b.u64() == 1;
  r.status = b.str();
  const auto n = static_cast<std::size_t>(b.u64());
  for (std::size_t k = 0; k < n; ++k) {
    r.history.names.push_back(b.str());
    r.history.units.push_back(b.str());
    r.history.columns.push_back(b.doubles());
  }
  r.history.time_s = b.doubles();
  return index;
}

}  // namespace

bool launched() {
  // Open MPI's mpirun, PMIx (srun --mpi=pmix), PMI-1/2 (srun, MPICH's mpiexec).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (const char* s = std::getenv(v); s && *s) return true;
  return false;
}

Session::Session() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();  // every rank gets the same level, so all stop here
    throw std::runtime_error("the MPI library does not support MPI_THREAD_SERIALIZED, which sixdof needs");
  }
}

Session::~Session() {
  MPI_Request r;
  MPI_Ibarrier(MPI_COMM_WORLD, &r);
  wait_sleeping(r);
  MPI_Finalize();
}

std::optional<BatchReport> run_batch(const Session& session, const sweeps::VariantSpec& spec,
                                     const reference::Catalog& catalog, const fs::path& data_dir,
                                     const fs::path& store_file, const BatchOptions& options) {
  try {
    BatchOptions o = options;
    if (session.rank() == 0) {
      Coordinator c(session, store_file);
      o.partition = &c;
      BatchReport r = batch::run_batch(spec, catalog, data_dir, store_file, o);
      r.ran_by_other_ranks = c.absorbed();
      return r;
    }
    int go = 0;
    broadcast_go(go);
    if (!go) return std::nullopt;
    Worker w(session.rank());
    o.partition = &w;
    o.quiet = true;   // rank 0 shows the progress
    o.resume = true;  // the shard that rank 0 made, every variant pending
    batch::run_batch(spec, catalog, data_dir, shard_path(store_file, session.rank()), o);
    return std::nullopt;
  } catch (const std::exception& e) {
    abort_job(session.rank(), e.what());
  }
}

std::optional<std::vector<CaseRun>> run_cases(const Session& session, const std::vector<const Scenario*>& scenarios,
                                              const RunSettings& settings, const fs::path& data_dir) {
  try {
    if (session.rank() == 0) {
      std::vector<CaseRun> runs(scenarios.size());
      for (std::size_t i = 0; i < runs.size(); ++i) {
        runs[i].scenario = scenarios[i];
        runs[i].settings = settings;
      }
      std::vector<std::size_t> all(scenarios.size());
      for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
      Dispenser d(all, session.size());
      d.start([&](std::vector<char>& bytes) {
        RunResult r;
        const std::size_t i = decode(bytes, r);
        if (i >= runs.size()) throw std::runtime_error("MPI: result for case index " + std::to_string(i));
        runs[i].result = std::move(r);
      });
      drain([&] { return d.next_local(); },
            [&](std::size_t i) { runs[i] = run_case(*scenarios[i], settings, data_dir); });
      d.join();
      return runs;
    }
    Requester req(std::nullopt);
    drain([&] { return req.next(); },
          [&](std::size_t i) { req.send_result(encode(i, run_case(*scenarios[i], settings, data_dir).result)); });
    req.done();
    return std::nullopt;
  } catch (const std::exception& e) {
    abort_job(session.rank(), e.what());
  }
}

}  // namespace sixdof::batch::mpi

