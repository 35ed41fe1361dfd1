// The solver backends against closed-form spectra: chains and membranes with known eigenvalues,
// and the dense backend as the reference for the sparse one where no closed form exists.
#include <Eigen/SVD>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "backend_cholmod_lanczos/cholmod_lanczos_backend.hpp"
#include "backend_dense/dense_backend.hpp"
#include "solver_checks.hpp"

namespace {

using namespace chladni;
using chladni::test::min_principal_cosine;
using chladni::test::unit_mass;
using chladni::test::worst_relative_error;
using chladni::test::worst_residual;
using Triplets = std::vector<Eigen::Triplet<double>>;

const double kPi = std::acos(-1.0);

SparseMatrix from_triplets(Eigen::Index n, const Triplets& t) {
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

/// Chain of unit springs: fixed ends give diagonal 2, free ends put 1 at both ends.
SparseMatrix chain(int n, bool free_ends) {
  Triplets t;
  for (int i = 0; i < n; ++i) {
    const bool end = i == 0 || i == n - 1;
    t.emplace_back(i, i, free_ends && end ? 1.0 : 2.0);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0);
      t.emplace_back(i + 1, i, -1.0);
    }
  }
  return from_triplets(n, t);
}

/// 5-point Laplacian on an nx-by-ny grid with fixed edges (diagonal 4).
SparseMatrix membrane_pencil(int nx, int ny) {
  Triplets t;
  auto id = [nx](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      t.emplace_back(id(i, j), id(i, j), 4.0);
      if (i + 1 < nx)
        t.emplace_back(id(i, j), id(i + 1, j), -1.0), t.emplace_back(id(i + 1, j), id(i, j), -1.0);
      if (j + 1 < ny)
        t.emplace_back(id(i, j), id(i, j + 1), -1.0), t.emplace_back(id(i, j + 1), id(i, j), -1.0);
    }
  return from_triplets(nx * ny, t);
}

SparseMatrix diagonal(const Eigen::VectorXd& d) {
  Triplets t;
  for (Eigen::Index i = 0; i < d.size(); ++i) t.emplace_back(i, i, d[i]);
  return from_triplets(d.size(), t);
}

GeneralizedProblem pencil(SparseMatrix K, SparseMatrix M) {
  GeneralizedProblem p;
  p.K = std::move(K);
  p.M = std::move(M);
  return p;
}

/// What the scenario loader does: every schema parameter gets its default.
ParamSet default_options(const BackendEntry& entry) {
  ParamSet opts(entry.name, {}, "solver.options");
  for (const auto& spec : entry.schema.specs())
    if (spec.default_value) opts.set(spec.name, *spec.default_value, {}, false);
  return opts;
}

SolverResult run_backend(const BackendEntry& entry, const GeneralizedProblem& p, int modes,
                         std::optional<double> shift = {}) {
  SolverRequest request;
  request.modes = modes;
  request.shift = shift;
  request.options = default_options(entry);
  return entry.factory()->solve(p, request);
}

std::vector<BackendEntry> all_backends() {
  return {dense_backend_entry(), cholmod_lanczos_backend_entry()};
}

/// Checks a converged result: the expected eigenvalues, M-normalised vectors, small residuals.
void check_modes(const GeneralizedProblem& p, const SolverResult& r,
                 const Eigen::VectorXd& expected) {
  REQUIRE(r.status == SolveStatus::Converged);
  REQUIRE(r.converged == expected.size());
  REQUIRE(r.vectors.cols() == expected.size());
  CHECK(worst_relative_error(r.eigenvalues, expected) <= 1e-10);
  CHECK(worst_residual(p, r) <= 1e-9);
  const Eigen::MatrixXd gram = r.vectors.transpose() * (p.M * r.vectors);
  CHECK((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff() <= 1e-9);
}

Eigen::VectorXd fixed_chain_eigenvalues(int n, int count) {
  Eigen::VectorXd l(count);
  for (int j = 1; j <= count; ++j) l[j - 1] = 2 - 2 * std::cos(j * kPi / (n + 1));
  return l;
}

Eigen::VectorXd membrane_eigenvalues(int nx, int ny, int count) {
  std::vector<double> l;
  for (int i = 1; i <= nx; ++i)
    for (int j = 1; j <= ny; ++j)
      l.push_back(4 - 2 * std::cos(i * kPi / (nx + 1)) - 2 * std::cos(j * kPi / (ny + 1)));
  std::sort(l.begin(), l.end());
  return Eigen::Map<Eigen::VectorXd>(l.data(), count);
}

/// [first, last) ranges of eigenvalues equal to relative 1e-8: the repeated clusters.
std::vector<std::pair<int, int>> clusters(const Eigen::VectorXd& l) {
  std::vector<std::pair<int, int>> out;
  int first = 0;
  for (int k = 1; k <= l.size(); ++k)
    if (k == l.size() || l[k] - l[k - 1] > 1e-8 * std::abs(l[k])) {
      out.emplace_back(first, k);
      first = k;
    }
  return out;
}

/// Positive masses on an n-by-n grid, random but invariant under the square's 8 symmetries, so
/// that the pencil has exactly repeated eigenvalues (the 2-D representations of the group).
Eigen::VectorXd symmetric_masses(int n, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  Eigen::VectorXd m(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      m[j * n + i] = 0.5 + static_cast<double>(engine() >> 11) * 0x1.0p-53;
  Eigen::VectorXd sym = Eigen::VectorXd::Zero(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a[] = {i, n - 1 - i}, b[] = {j, n - 1 - j};
      for (int x : a)
        for (int y : b) sym[j * n + i] += m[y * n + x] + m[x * n + y];
    }
  return sym / 8.0;
}

}  // namespace

TEST_CASE("fixed chain: both backends match 2 - 2cos(j pi/(n+1))", "[backends]") {
  const int n = 200;
  const auto p = unit_mass(chain(n, false));
  for (const auto& backend : all_backends()) {
    INFO("backend " << backend.name);
    check_modes(p, run_backend(backend, p, 20), fixed_chain_eigenvalues(n, 20));
  }
}

TEST_CASE("fixed 30x20 membrane: both backends match the closed form", "[backends]") {
  const auto p = unit_mass(membrane_pencil(30, 20));
  for (const auto& backend : all_backends()) {
    INFO("backend " << backend.name);
    check_modes(p, run_backend(backend, p, 20), membrane_eigenvalues(30, 20, 20));
  }
}

TEST_CASE("random diagonal mass: sparse eigenvalues match the dense ones", "[backends]") {
  const int nx = 30, ny = 20;
  std::mt19937_64 engine(42);
  Eigen::VectorXd m(nx * ny);
  for (auto& v : m) v = 0.2 + 2.0 * static_cast<double>(engine() >> 11) * 0x1.0p-53;
  const auto p = pencil(membrane_pencil(nx, ny), diagonal(m));
  const auto dense = run_backend(dense_backend_entry(), p, 20);
  const auto sparse = run_backend(cholmod_lanczos_backend_entry(), p, 20);
  check_modes(p, dense, dense.eigenvalues);
  check_modes(p, sparse, dense.eigenvalues);
  for (int k = 0; k < 20; ++k)
    CHECK(min_principal_cosine(dense.vectors.col(k), sparse.vectors.col(k), p.M) >= 1 - 1e-8);
}

TEST_CASE("symmetric random mass: repeated eigenspaces agree by principal angles", "[backends]") {
  const int n = 16, modes = 24;
  const auto p = pencil(membrane_pencil(n, n), diagonal(symmetric_masses(n, 7)));
  const auto dense = run_backend(dense_backend_entry(), p, n * n);
  const auto sparse = run_backend(cholmod_lanczos_backend_entry(), p, modes);
  check_modes(p, sparse, dense.eigenvalues.head(modes));
  int repeated = 0;
  for (const auto& [first, last] : clusters(dense.eigenvalues)) {
    if (last > modes) break;  // a cluster cut by the number of modes has no complete subspace
    const int size = last - first;
    repeated += size > 1;
    INFO("cluster [" << first << ", " << last << ")");
    CHECK(min_principal_cosine(dense.vectors.middleCols(first, size),
                               sparse.vectors.middleCols(first, size), p.M) >= 1 - 1e-8);
  }
  CHECK(repeated >= 3);  // the test is about repeated clusters: make sure it has some
}

TEST_CASE("free chain: singular K gives a zero mode, the rest 2 - 2cos(j pi/n)", "[backends]") {
  const int n = 200, modes = 12;
  const auto p = unit_mass(chain(n, true));
  for (const auto& backend : all_backends()) {
    INFO("backend " << backend.name);
    const auto r = run_backend(backend, p, modes);
    REQUIRE(r.status == SolveStatus::Converged);
    REQUIRE(r.converged == modes);
    CHECK(std::abs(r.eigenvalues[0]) < 1e-10);
    Eigen::VectorXd expected(modes - 1);
    for (int j = 1; j < modes; ++j) expected[j - 1] = 2 - 2 * std::cos(j * kPi / n);
    CHECK(worst_relative_error(r.eigenvalues.tail(modes - 1), expected) <= 1e-10);
    CHECK(worst_residual(p, r) <= 1e-9);
  }
}

TEST_CASE("eigen backend: result bookkeeping is filled", "[backends]") {
  const auto p = unit_mass(membrane_pencil(30, 20));
  const auto r = run_backend(cholmod_lanczos_backend_entry(), p, 20);
  REQUIRE(r.status == SolveStatus::Converged);
  CHECK(r.shift < 0);
  CHECK(r.shift == automatic_shift(p));
  CHECK(r.iterations >= 0);  // restarts: a solve may converge in its first factorization
  CHECK(r.iterations <= SolverRequest{}.max_iterations);
  CHECK(r.operations >= 20);
  CHECK(r.factorization_seconds >= 0);
  CHECK(r.iteration_seconds > 0);
}

TEST_CASE("every factorization and ordering option gives the same modes", "[backends]") {
  const auto p = unit_mass(membrane_pencil(30, 20));
  const auto entry = cholmod_lanczos_backend_entry();
  for (const char* method : {"cholmod", "simplicial"})
    for (const char* ordering : {"auto", "amd", "metis", "nesdis"})
      for (long long ncv : {0LL, 60LL}) {
        INFO(method << " " << ordering << " ncv " << ncv);
        SolverRequest request;
        request.options = default_options(entry);
        request.options.set("factorization", std::string(method), {}, true);
        request.options.set("ordering", std::string(ordering), {}, true);
        request.options.set("ncv", ncv, {}, true);
        check_modes(p, entry.factory()->solve(p, request), membrane_eigenvalues(30, 20, 20));
      }
}

TEST_CASE("a shift inside the spectrum returns the modes nearest it", "[backends]") {
  const int n = 200, modes = 6;
  const auto p = unit_mass(chain(n, false));
  const Eigen::VectorXd all = fixed_chain_eigenvalues(n, n);
  const double sigma = 0.5 * (all[49] + all[50]) + 1e-4;  // K - σM indefinite: LDLᵀ fallback
  for (const auto& backend : all_backends()) {
    INFO("backend " << backend.name);
    const auto r = run_backend(backend, p, modes, sigma);
    check_modes(p, r, all.segment(47, modes));
  }
}

TEST_CASE("same request twice gives bit-identical eigenvalues", "[backends]") {
  const auto p =
      pencil(membrane_pencil(30, 20), diagonal(Eigen::VectorXd::LinSpaced(600, 1.0, 3.0)));
  for (const auto& backend : all_backends()) {
    INFO("backend " << backend.name);
    const auto a = run_backend(backend, p, 20);
    const auto b = run_backend(backend, p, 20);
    REQUIRE(a.eigenvalues.size() == 20);
    CHECK(a.eigenvalues == b.eigenvalues);
    CHECK(a.vectors == b.vectors);
  }
}

TEST_CASE("dense backend refuses a problem above max_unknowns", "[backends]") {
  const auto p = unit_mass(chain(6001, false));
  const auto r = run_backend(dense_backend_entry(), p, 5);
  CHECK(r.status == SolveStatus::Failed);
  CHECK(r.converged == 0);
  CHECK(r.message.find("eigen") != std::string::npos);
  CHECK(r.message.find("6000") != std::string::npos);
}

TEST_CASE("as many modes as unknowns, or more, do not crash", "[backends]") {
  for (int n : {10, 16, 40})
    for (int extra : {-1, 0, 3}) {
      const int modes = n + extra;
      const auto p = unit_mass(chain(n, false));
      for (const auto& backend : all_backends()) {
        INFO("backend " << backend.name << " n " << n << " modes " << modes);
        const auto r = run_backend(backend, p, modes);
        check_modes(p, r, fixed_chain_eigenvalues(n, std::min(modes, n)));
        if (modes > n) CHECK(!r.message.empty());
      }
    }
}

TEST_CASE("eigen backend fails without throwing on bad input", "[backends]") {
  const auto entry = cholmod_lanczos_backend_entry();
  const auto p = unit_mass(chain(100, false));
  SolverRequest request;
  request.options = default_options(entry);
  request.start_scale = 0;  // a zero start vector: Spectra refuses it
  const SolverResult refused = entry.factory()->solve(p, request);
  CHECK(refused.status == SolveStatus::Failed);
  // Spectra's own words come after chladni's account of what failed and what to do.
  CHECK_THAT(refused.message,
             Catch::Matchers::StartsWith(
                 "the eigen backend's iteration stopped with an error from a library") &&
                 Catch::Matchers::Contains("The library said: "));
  request.start_scale = 1;
  request.modes = 0;
  CHECK(entry.factory()->solve(p, request).status == SolveStatus::Failed);
  request.modes = 5;
  const auto empty = pencil(SparseMatrix(0, 0), SparseMatrix(0, 0));
  CHECK(entry.factory()->solve(empty, request).status == SolveStatus::Failed);
}

TEST_CASE("the eigen backend's methods agree on a pencil scaled far from 1", "[backends]") {
  // Spectra's Lanczos once returned wrong eigenpairs marked converged when M's entries were
  // 1e35 (an absolute test on M-normalised vectors of size 1e-17); the pencil's scale changes
  // no eigenvalue, and the vectors keep xᵀMx = 1.
  const auto entry = cholmod_lanczos_backend_entry();
  for (const double scale : {1e-100, 1e35, 1e100}) {
    const auto p =
        pencil(scale * membrane_pencil(10, 10), scale * diagonal(Eigen::VectorXd::Ones(100)));
    const Eigen::VectorXd expected = membrane_eigenvalues(10, 10, 4);
    for (const char* method : {"lanczos", "block"}) {
      INFO("scale " << scale << ", method " << method);
      SolverRequest request;
      request.modes = 4;
      request.options = default_options(entry);
      request.options.set("method", std::string(method), {}, true);
      check_modes(p, entry.factory()->solve(p, request), expected);
    }
  }
}
