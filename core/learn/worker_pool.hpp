#pragma once
// A fork-join pool for the trainer's lockstep env steps (`--env-threads`): run(n, f) calls
// f(0) .. f(n - 1), item i on thread i % threads (thread 0 is the caller), and returns when
// all are done. Which thread runs an item changes nothing it computes, so a job whose items
// touch disjoint data gives the same bits on 1 thread or many.
//
// A condition variable wakes the workers (a no-op job on two threads measured 9 to 44 us):
// worth it when an item costs far more, as a MuJoCo crane step (about 0.35 ms) does, not for
// an ODE plant's microseconds.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rlx {

class WorkerPool {
 public:
  // threads >= 1: threads - 1 worker threads beside the caller.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Every f(i) runs even when one throws; then the exception of the lowest i that threw is
  // rethrown (the one a serial loop would have met first).
  void run(int n, const std::function<void(int)>& f);

 private:
  void work(int t);
  void run_share(int t);

  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  long generation_ = 0;
  int busy_ = 0;  // workers still on the current job
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;  // one per item of the current job
  std::vector<std::thread> workers_;
};

}  // namespace rlx
