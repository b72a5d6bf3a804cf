#include "core/learn/worker_pool.hpp"

#include <stdexcept>

namespace rlx {

WorkerPool::WorkerPool(int threads) {
  if (threads < 1) throw std::invalid_argument("WorkerPool: threads must be >= 1");
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::run_share(int t) {
  const int stride = threads();
  for (int i = t; i < n_; i += stride) {
    try {
      (*job_)(i);
    } catch (...) {
      errors_[static_cast<std::size_t>(i)] = std::current_exception();  // own slot: no race
    }
  }
}

void WorkerPool::work(int t) {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    run_share(t);
    bool last = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      last = --busy_ == 0;
    }
    if (last) done_.notify_one();
  }
}

void WorkerPool::run(int n, const std::function<void(int)>& f) {
  if (n <= 0) return;
  errors_.assign(static_cast<std::size_t>(n), nullptr);
  if (workers_.empty() || n == 1) {
    job_ = &f;
    n_ = n;
    run_share(0);
  } else {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      job_ = &f;
      n_ = n;
      busy_ = static_cast<int>(workers_.size());
      ++generation_;
    }
    start_.notify_all();
    run_share(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
  }
  job_ = nullptr;
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace rlx
