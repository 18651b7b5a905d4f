// The build with MPI (POPSIM_MPI=ON): rank 0 hands out tasks and gathers the results. The MPI
// calls go through popsim_mpi.so's table (mpi_calls.hpp), opened only under a launcher.
//
// Protocol (MPI_COMM_WORLD, only each rank's main thread calls MPI):
//   worker -> 0  kResults: the records of its last chunk (replicate_record.hpp), empty at
//                first; it asks for the next chunk by sending them
//   0 -> worker  kTasks:   (ensemble, replicate) pairs as int32, at most `threads` of them;
//                none: the worker is done
//   worker -> 0  kFailed:  the message of an exception on the worker (it then leaves)
// Rank 0 computes too: its own threads take tasks from the same list, on a thread of their
// own, while the main thread serves the workers. Every record reaches rank 0's sink, which
// stores it by index (and appends it to the checkpoint), so the outputs are the same bytes as
// a single-process run. A failure anywhere stops the handing out; the running chunks finish
// and are kept; then the failure is rethrown on rank 0 (Interrupted included).
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "mpi_calls.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/ensemble/distributed.hpp"

namespace popsim {
namespace {

constexpr int kResults = 1;
constexpr int kTasks = 2;
constexpr int kFailed = 3;

enum class Exchange { never, open, closed };

int g_rank = 0;
int g_count = 1;
bool g_initialized = false;
Exchange g_exchange = Exchange::never;

bool started_by_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

// A message found by probe(): who sent it, with which tag, how many elements long.
struct Probed {
  int source = 0;
  int tag = 0;
  int count = 0;
};

// Waits for the next message from `source` with `tag` (kMpiAny: any), its length in `data`.
Probed probe(int source, int tag, int data) {
  Probed found;
  int arrived = 0;
  mpi_calls().probe(source, tag, 1, data, &arrived, &found.source, &found.tag, &found.count);
  return found;
}

// The next message from any rank, if one has arrived (its length in bytes).
bool probe_any_now(Probed& found) {
  int arrived = 0;
  mpi_calls().probe(kMpiAny, kMpiAny, 0, kPopsimMpiBytes, &arrived, &found.source, &found.tag,
                    &found.count);
  return arrived != 0;
}

std::string receive_bytes(const Probed& probed) {
  std::string bytes(static_cast<std::size_t>(probed.count), '\0');
  mpi_calls().receive(bytes.data(), probed.count, kPopsimMpiBytes, probed.source, probed.tag);
  return bytes;
}

void send_bytes(const std::string& bytes, int destination, int tag) {
  mpi_calls().send(bytes.data(), static_cast<int>(bytes.size()), kPopsimMpiBytes, destination, tag);
}

void send_pairs(const std::vector<std::int32_t>& pairs, int destination) {
  mpi_calls().send(pairs.data(), static_cast<int>(pairs.size()), kPopsimMpiInt32, destination,
                   kTasks);
}

// Rank 0's list of tasks, shared by its own threads and the workers' requests.
class TaskList {
 public:
  explicit TaskList(const std::vector<ReplicateTask>& tasks) : tasks_(tasks) {}
  bool next(ReplicateTask& task) {
    const std::lock_guard lock(mutex_);
    if (stopped_ || next_ == tasks_.size()) return false;
    task = tasks_[next_++];
    return true;
  }
  std::vector<std::int32_t> chunk(int size) {
    std::vector<std::int32_t> pairs;
    ReplicateTask task;
    while (static_cast<int>(pairs.size()) < 2 * size && next(task))
      pairs.insert(pairs.end(), {task.ensemble, task.replicate});
    return pairs;
  }
  void stop() {
    const std::lock_guard lock(mutex_);
    stopped_ = true;
  }

 private:
  const std::vector<ReplicateTask>& tasks_;
  std::mutex mutex_;
  std::size_t next_ = 0;
  bool stopped_ = false;
};

// Keeps the first failure; later ones are consequences.
struct Failure {
  std::mutex mutex;
  std::exception_ptr first;
  void set(std::exception_ptr error) {
    const std::lock_guard lock(mutex);
    if (!first) first = std::move(error);
  }
};

// One message from a worker: its records go to the sink; returns false when it left.
bool serve_message(const Probed& probed, TaskList& list, int threads, const RecordSink& sink,
                   Failure& failure) {
  const std::string bytes = receive_bytes(probed);
  if (probed.tag == kFailed) {
    list.stop();
    failure.set(bytes == "interrupted"
                    ? std::make_exception_ptr(Interrupted())
                    : std::make_exception_ptr(RuntimeFailure(
                          "rank " + std::to_string(probed.source) + " failed: " + bytes)));
    return false;
  }
  try {
    DecodedRecords decoded = decode_records(bytes);
    if (decoded.damaged_tail)
      throw RuntimeFailure("rank " + std::to_string(probed.source) + " sent a damaged record");
    for (ReplicateRecord& record : decoded.records) sink(std::move(record));
  } catch (...) {
    list.stop();
    failure.set(std::current_exception());
  }
  if (stop_requested()) list.stop();
  const std::vector<std::int32_t> tasks = list.chunk(threads);
  send_pairs(tasks, probed.source);
  return !tasks.empty();
}

void serve_as_root(const std::vector<ReplicateTask>& tasks, int threads, const TaskRunner& run,
                   const RecordSink& sink) {
  TaskList list(tasks);
  Failure failure;
  std::thread local([&] {
    try {
      run_local_tasks([&](ReplicateTask& task) { return list.next(task); }, threads, run, sink);
    } catch (...) {
      list.stop();
      failure.set(std::current_exception());
    }
  });
  int active = g_count - 1;
  while (active > 0) {
    Probed probed;
    if (!probe_any_now(
            probed)) {  // poll gently: this thread must not take a core from the local workers
      if (stop_requested()) list.stop();
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    if (!serve_message(probed, list, threads, sink, failure)) --active;
  }
  local.join();
  if (failure.first) std::rethrow_exception(failure.first);
}

// A worker's chunk, run on its own threads; the records encoded in task order.
std::string run_chunk(const std::vector<std::int32_t>& pairs, int threads, const TaskRunner& run) {
  std::vector<ReplicateTask> tasks;
  for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) tasks.push_back({pairs[k], pairs[k + 1]});
  std::vector<ReplicateRecord> records(tasks.size());
  run_task_list(tasks, threads, run, [&](ReplicateRecord&& record) {
    for (std::size_t k = 0; k < tasks.size(); ++k)
      if (tasks[k].ensemble == record.ensemble && tasks[k].replicate == record.replicate)
        records[k] = std::move(record);
  });
  std::string bytes;
  for (const ReplicateRecord& record : records) append_record(bytes, record);
  return bytes;
}

void work_for_root(int threads, const TaskRunner& run) {
  std::string results;
  while (true) {
    send_bytes(results, 0, kResults);
    const Probed probed = probe(0, kTasks, kPopsimMpiInt32);
    std::vector<std::int32_t> pairs(static_cast<std::size_t>(probed.count));
    mpi_calls().receive(pairs.data(), probed.count, kPopsimMpiInt32, 0, kTasks);
    if (pairs.empty()) return;
    try {
      results = run_chunk(pairs, threads, run);
    } catch (const Interrupted&) {
      send_bytes("interrupted", 0, kFailed);
      throw;
    } catch (const std::exception& e) {
      send_bytes(e.what(), 0, kFailed);
      throw;
    }
  }
}

}  // namespace

DistributedSession::DistributedSession(int& argc, char**& argv) {
  if (!started_by_launcher()) return;
  mpi_calls().init(&argc, &argv, &g_rank, &g_count);  // throws if the module is missing
  g_initialized = true;
}

int DistributedSession::finish(int status) {
  if (!g_initialized) return status;
  // 1 and 4 are a validation's verdicts (failed, inconclusive): every rank returns them after
  // the exchange, nobody waits.
  const bool verdict = status == 0 || status == 1 || status == 4;
  const bool others_may_wait =
      g_exchange == Exchange::open || (g_exchange == Exchange::never && !verdict && g_count > 1);
  if (others_may_wait) mpi_calls().abort(status);
  mpi_calls().finalize();
  return status;
}

int process_rank() {
  return g_rank;
}

int process_count() {
  return g_count;
}

int value_of_output_rank(int value) {
  if (!g_initialized || g_count == 1) return value;
  // Waiting ranks poll gently: a blocking broadcast spins, and would take a core from rank 0,
  // which may be running a part on its own (the mean field) meanwhile.
  mpi_calls().start_broadcast(&value);
  int done = 0;
  mpi_calls().test_broadcast(&done);
  while (!done) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    mpi_calls().test_broadcast(&done);
  }
  return value;
}

void execute_tasks(const std::vector<ReplicateTask>& tasks, int threads, const TaskRunner& run,
                   const RecordSink& sink) {
  if (g_count == 1) return run_task_list(tasks, threads, run, sink);
  g_exchange = Exchange::open;
  try {
    if (g_rank == 0)
      serve_as_root(tasks, threads, run, sink);
    else
      work_for_root(threads, run);
  } catch (...) {
    g_exchange = Exchange::closed;  // both sides throw only once the other ranks know
    throw;
  }
  g_exchange = Exchange::closed;
}

}  // namespace popsim
