#include "backend_cholmod_lanczos/factorization/worker_team.hpp"

#include <algorithm>

#include "chladni/blas_threads.hpp"

namespace chladni::cholmod_lanczos {

int default_team_size(int requested) {
  if (requested > 0) return requested;
  const int blas = blas_thread_count();
  return blas > 0 ? blas : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

WorkerTeam::WorkerTeam(int size) {
  try {
    for (int t = 1; t < size; ++t) helpers_.emplace_back([this, t] { serve(t); });
  } catch (...) {  // no more threads (a process limit): stop the ones made, then report
    stop();
    throw;
  }
}

WorkerTeam::~WorkerTeam() { stop(); }

void WorkerTeam::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& h : helpers_) h.join();
  helpers_.clear();
}

void WorkerTeam::run(const std::function<void(int)>& task) {
  if (helpers_.empty()) return task(0);
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    busy_ = static_cast<int>(helpers_.size());
    ++generation_;
  }
  start_.notify_all();
  task(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return busy_ == 0; });
  task_ = nullptr;
}

void WorkerTeam::serve(int member) {
  unsigned long seen = 0;
  while (true) {
    const std::function<void(int)>* task = nullptr;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      task = task_;
    }
    (*task)(member);
    std::lock_guard lock(mutex_);
    if (--busy_ == 0) done_.notify_one();
  }
}

}  // namespace chladni::cholmod_lanczos
