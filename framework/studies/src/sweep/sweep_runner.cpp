#include "chladni/sweep_runner.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "chladni/blas_threads.hpp"
#include "chladni/npy_matrix.hpp"
#include "chladni/stopwatch.hpp"

namespace chladni {
namespace fs = std::filesystem;
namespace {

using Clock = SteadyClock;

// An earlier sweep leaves sweep.json, or (interrupted) point directories with sweep_point.json.
bool holds_a_sweep(const fs::path& out) {
  if (fs::exists(out / "sweep.json")) return true;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out / "points", ec))
    if (fs::exists(e.path() / kPointKeyFile)) return true;
  return false;
}

// A sweep directory is ours when it is new, empty or holds an earlier sweep; never a user's
// own folder.
void prepare_directory(const fs::path& out) {
  if (fs::exists(out) && (!fs::is_directory(out) || !(fs::is_empty(out) || holds_a_sweep(out))))
    throw std::runtime_error(fmt::format(
        "output directory '{}' exists and is not a chladni sweep; refusing to write into it",
        out.string()));
  std::error_code ec;
  // An earlier sweep's tables must not pass for this one's while it runs.
  for (const char* stale : {"sweep.csv", "sweep.json", "index.html"}) fs::remove(out / stale, ec);
  fs::create_directories(out / "points", ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("cannot create '{}': {}", (out / "points").string(), ec.message()));
}

// The tracking inputs and the point's identity go into the point directory before it is
// committed, so a directory that exists is complete.
FigureMaker point_files(const SweepPlanPoint& p, const SweepSpec& spec) {
  return [&p, &spec](const RunData& data, const std::string& dir) {
    // modes.npy (kPointModesFile) is written by the run itself.
    write_npy(data.system.problem.M * data.modal.vectors, dir + "/" + kPointMassModesFile);
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
      values[spec.axes[a].name] = p.point.values[a];
    std::ofstream out(dir + "/" + kPointKeyFile);
    const bool converged = data.modal.solver.status == SolveStatus::Converged;
    out << nlohmann::json{{"point", p.point.index + 1},
                          {"key", p.key},
                          {"values", values},
                          {"converged", converged}}
               .dump(2)
        << "\n";
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}/{}'", dir, kPointKeyFile));
  };
}

// One worker's state: its backend and the modes of the last point it solved.
struct Worker {
  std::unique_ptr<SolverBackend> backend;
  Eigen::MatrixXd last_modes;
  int threads = 0;  ///< SolverRequest::threads of its solves: 1 when workers share the cores
};

PointRun run_point(const SweepPlan& plan, const SweepPlanPoint& p, const Registry& registry,
                   const SweepRunOptions& options, Worker& worker) {
  PointRun result;
  const auto start = Clock::now();
  try {
    Scenario scenario = p.scenario;
    RunOptions run;
    run.out_dir = (fs::path(options.out_dir) / p.dir).string();
    run.figures = options.figures;
    run.extra_outputs = point_files(p, plan.spec);
    scenario.solver.request.threads = worker.threads;
    if (options.reuse) {
      if (!worker.backend) worker.backend = registry.backend(scenario.solver.backend).factory();
      run.backend = worker.backend.get();
      scenario.solver.request.start_basis = worker.last_modes;
    }
    std::ostringstream log;  // the per-run header line would interleave with the progress
    RunOutcome out = run_scenario(scenario, registry, run, log);
    result.computed = true;
    result.converged = out.converged;
    result.reused = out.modal.solver.reused;
    result.iterations = out.modal.solver.iterations;
    if (out.modal.solver.status == SolveStatus::Failed)
      result.error = "the solve failed: " + out.modal.solver.message;
    if (options.reuse) worker.last_modes = std::move(out.modal.vectors);
  } catch (const InputError& e) {
    result.error = e.diagnostics().format();
  } catch (const std::exception& e) {
    result.error = e.what();
  } catch (...) {  // a plugin's own exception type must not end the whole sweep
    result.error = "unknown exception";
  }
  result.seconds = seconds_since(start);
  return result;
}

// Prints points done out of total, the rate and an estimate of the time left.
class Progress {
 public:
  Progress(const SweepRunOptions& o, std::size_t total, std::size_t resumed)
      : options_(o), total_(total), done_(resumed), resumed_(resumed) {}

  void point_done(const SweepPlanPoint& p, const PointRun& r) {
    std::lock_guard lock(mutex_);
    ++done_;
    if (!options_.progress) return;
    if (options_.progress_is_terminal) {
      line();
    } else {
      fmt::print(*options_.progress, "{}point {} ({}) {} in {:.2f} s; {}\n", prefix(),
                 p.point.index + 1, p.label, r.error.empty() ? "done" : "FAILED", r.seconds,
                 status());
    }
  }
  void tick() {
    std::lock_guard lock(mutex_);
    if (options_.progress && options_.progress_is_terminal) line();
  }
  void finish() {
    std::lock_guard lock(mutex_);
    if (options_.progress && options_.progress_is_terminal) fmt::print(*options_.progress, "\n");
  }

 private:
  std::string prefix() const {
    return options_.group.size > 1 ? fmt::format("sweep [rank {}]: ", options_.group.rank)
                                   : "sweep: ";
  }
  std::string status() const {
    const double elapsed = seconds_since(start_);
    const auto computed = done_ - resumed_;
    const double rate = elapsed > 0 ? computed / elapsed : 0;
    const std::string eta =
        rate > 0 ? fmt::format("ETA {:.0f} s", (total_ - done_) / rate) : "ETA ?";
    return fmt::format("{}/{} points{}, {:.2f} points/s, {}", done_, total_,
                       resumed_ ? fmt::format(" ({} resumed)", resumed_) : "", rate, eta);
  }
  void line() {
    fmt::print(*options_.progress, "\r{}{}   ", prefix(), status()), options_.progress->flush();
  }

  const SweepRunOptions& options_;
  std::size_t total_, done_, resumed_;
  Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
};

}  // namespace

bool point_is_complete(const std::string& dir, const std::string& key) {
  const fs::path d(dir);
  for (const char* f : {"summary.json", kPointModesFile, kPointMassModesFile, kPointKeyFile})
    if (!fs::exists(d / f)) return false;
  try {
    std::ifstream in(d / kPointKeyFile);
    // A point that did not converge is computed again: a rerun may be given more iterations.
    const auto j = nlohmann::json::parse(in);
    return j.at("key").get<std::string>() == key && j.value("converged", false);
  } catch (const std::exception&) {
    return false;  // unreadable: computed again
  }
}

SweepRunOutcome run_sweep_points(const SweepPlan& plan, const Registry& registry,
                                 const SweepRunOptions& options) {
  const auto start = Clock::now();
  if (options.group.rank == 0) prepare_directory(options.out_dir);
  options.group.sum_all(0);  // the directory exists before any process writes into it
  SweepRunOutcome outcome;
  outcome.points.resize(plan.points.size());
  std::vector<std::size_t> todo;
  std::size_t mine = 0;
  for (std::size_t k = 0; k < plan.points.size(); ++k) {
    if (static_cast<int>(k % options.group.size) != options.group.rank) continue;
    ++mine;
    const auto& p = plan.points[k];
    if (point_is_complete((fs::path(options.out_dir) / p.dir).string(), p.key))
      outcome.points[k].resumed = true;
    else
      todo.push_back(k);
  }
  Progress progress(options, mine, mine - todo.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> running{0};
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  auto work = [&] {
    Worker worker;
    worker.threads = jobs > 1 ? 1 : 0;
    for (std::size_t t; (t = next++) < todo.size();) {
      const std::size_t k = todo[t];
      outcome.points[k] = run_point(plan, plan.points[k], registry, options, worker);
      progress.point_done(plan.points[k], outcome.points[k]);
    }
    --running;
  };
  running = jobs;
  const int blas_threads = jobs > 1 ? set_blas_threads(1) : 0;
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(work);
  while (running > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    progress.tick();
  }
  for (auto& t : pool) t.join();
  if (blas_threads > 0) set_blas_threads(blas_threads);
  progress.finish();

  long long computed = 0, resumed = 0, failed = 0, not_converged = 0;
  for (const auto& r : outcome.points) {
    computed += r.computed;
    resumed += r.resumed;
    failed += !r.error.empty();
    not_converged += r.computed && r.error.empty() && !r.converged;
  }
  outcome.computed = static_cast<int>(options.group.sum_all(computed));
  outcome.resumed = static_cast<int>(options.group.sum_all(resumed));
  outcome.failed = static_cast<int>(options.group.sum_all(failed));
  outcome.not_converged = static_cast<int>(options.group.sum_all(not_converged));
  outcome.seconds = seconds_since(start);
  return outcome;
}

}  // namespace chladni
