// The cholmod_lanczos backend's solve alone on the seed's fixed n x n sheet (5-point Laplacian,
// unit masses), for a list of mode counts or a band: spectrum slicing against the single block
// Lanczos run, each eigenvalue checked one to one against the closed form
// 4 − 2cos(iπ/(n+1)) − 2cos(jπ/(n+1)), and the time per mode.
//
// usage: build/bin/chladni_bench_slicing [--n 150] [--method slicing|block|auto]
//            [--slice 40] [--band λ1 λ2] [modes ...]          (default modes: 100 200 400 1000)
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "backend_cholmod_lanczos/cholmod_lanczos_backend.hpp"

namespace {

using namespace chladni;
using Clock = std::chrono::steady_clock;

SparseMatrix membrane(int n) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = j * n + i;
      t.emplace_back(k, k, 4.0);
      if (i + 1 < n) t.emplace_back(k + 1, k, -1.0), t.emplace_back(k, k + 1, -1.0);
      if (j + 1 < n) t.emplace_back(k + n, k, -1.0), t.emplace_back(k, k + n, -1.0);
    }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

std::vector<double> closed_form(int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j)
      v.push_back(4 - 2 * std::cos(i * M_PI / (n + 1)) - 2 * std::cos(j * M_PI / (n + 1)));
  std::sort(v.begin(), v.end());
  return v;
}

SolverRequest request_for(const std::string& method, long long slice, int modes) {
  const BackendEntry entry = cholmod_lanczos_backend_entry();
  SolverRequest r;
  r.modes = modes;
  r.options = ParamSet(entry.name, {}, "solver.options");
  for (const auto& spec : entry.schema.specs())
    if (spec.default_value) r.options.set(spec.name, *spec.default_value, {}, false);
  r.options.set("method", method, {}, true);
  r.options.set("slice_modes", slice, {}, true);
  return r;
}

void report(const SolverResult& r, const std::vector<double>& exact, double seconds, int asked) {
  double worst = 0;
  for (Eigen::Index i = 0; i < r.eigenvalues.size(); ++i) {
    const double want = exact[static_cast<std::size_t>(r.first_index + i)];
    worst = std::max(worst, std::fabs(r.eigenvalues[i] - want) / want);
  }
  fmt::print(
      "modes {:5d} (returned {:5d}, numbers {}..{}): {:7.2f} s, {:6.2f} ms per mode, factor "
      "{:.2f} s, iterate {:.2f} s, worst relative error {:.1e}, {}\n  {}\n",
      asked, r.eigenvalues.size(), r.first_index + 1, r.first_index + r.eigenvalues.size(), seconds,
      1e3 * seconds / std::max<Eigen::Index>(1, r.eigenvalues.size()), r.factorization_seconds,
      r.iteration_seconds, worst,
      r.status == SolveStatus::Converged ? "converged" : "NOT CONVERGED: " + r.message, r.method);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 150;
  long long slice = 0;
  std::string method = "slicing";
  std::vector<int> counts;
  std::optional<EigenvalueInterval> band;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--n" && i + 1 < argc)
      n = std::atoi(argv[++i]);
    else if (a == "--method" && i + 1 < argc)
      method = argv[++i];
    else if (a == "--slice" && i + 1 < argc)
      slice = std::atoll(argv[++i]);
    else if (a == "--band" && i + 2 < argc) {
      const double lo = std::atof(argv[++i]);
      band = EigenvalueInterval{lo, std::atof(argv[++i])};
    } else
      counts.push_back(std::atoi(a.c_str()));
  }
  if (counts.empty() && !band) counts = {100, 200, 400, 1000};
  GeneralizedProblem p;
  p.K = membrane(n);
  p.M = SparseMatrix(n * n, n * n);
  p.M.setIdentity();
  const std::vector<double> exact = closed_form(n);
  fmt::print("fixed {0} x {0} sheet, method {1}\n", n, method);
  const auto backend = cholmod_lanczos_backend_entry().factory();
  if (band) counts = {1};
  for (int modes : counts) {
    SolverRequest r = request_for(method, slice, modes);
    r.interval = band;
    const auto start = Clock::now();
    const SolverResult out = backend->solve(p, r);
    report(out, exact, std::chrono::duration<double>(Clock::now() - start).count(), modes);
  }
}
