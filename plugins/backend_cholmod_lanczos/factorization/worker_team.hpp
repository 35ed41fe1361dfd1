#pragma once
// A fixed team of threads that runs one task at a time on all of them: the supernodal solves
// fork and join four times per chunk of right-hand sides, and starting threads each time cost
// more than the solve itself on small problems (docs/performance.md, "Inside the
// cholmod_lanczos backend"). The block method's products share the team (block/team_products.hpp).
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace chladni::cholmod_lanczos {

/// The backend's threads: `requested` (SolverRequest::threads) when positive (1 per worker in a
/// parallel sweep), else the BLAS's count (OPENBLAS_NUM_THREADS when the user sets it), else the
/// cores.
int default_team_size(int requested);

class WorkerTeam {
 public:
  /// `size` ≥ 1 threads in all: this one and size - 1 helpers. Throws std::system_error when
  /// the threads cannot be started (having stopped those that were).
  explicit WorkerTeam(int size);
  ~WorkerTeam();
  WorkerTeam(const WorkerTeam&) = delete;
  WorkerTeam& operator=(const WorkerTeam&) = delete;

  int size() const { return static_cast<int>(helpers_.size()) + 1; }
  /// Runs task(t) for t = 0 … size()-1 (t = 0 on the calling thread) and returns when all are
  /// done. The task must not throw, and one thread at a time may call run (the team belongs to
  /// one solver object, which is not for concurrent use).
  void run(const std::function<void(int)>& task);

 private:
  void serve(int member);
  void stop();

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* task_ = nullptr;
  unsigned long generation_ = 0;
  int busy_ = 0;
  bool stopping_ = false;
};

}  // namespace chladni::cholmod_lanczos
