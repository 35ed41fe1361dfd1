// The central-difference beam of seed §4: the cantilever must be the seed's matrix exactly, and
// every end condition must give a symmetric, positive semi-definite K that converges at second
// order to the Euler–Bernoulli continuum.
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "physics_scenarios.hpp"

using namespace chladni;
using namespace chladni::physics_test;

namespace {

// Seed Appendix C: sptoeplitz([6 -4 1 0...]) with the clamped first row and the free last two.
Eigen::MatrixXd seed_cantilever_matrix(int n) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  const double stencil[5] = {1, -4, 6, -4, 1};
  for (int i = 0; i < n; ++i)
    for (int o = -2; o <= 2; ++o)
      if (i + o >= 0 && i + o < n) A(i, i + o) = stencil[o + 2];
  A(0, 0) = 7;
  A(n - 2, n - 2) = 5;
  A(n - 2, n - 1) = -2;
  A(n - 1, n - 3) = 2;
  A(n - 1, n - 2) = -4;
  A(n - 1, n - 1) = 2;
  return A;
}

Built beam(int n, double h, const std::string& left, const std::string& right, int modes = 10) {
  return build_text(fmt::format(R"(
components:
  - {{type: beam_segment, name: beam, n: {}, EI: 1, mu: 1, h: {}, left: {}, right: {}}}
solver: {{modes: {}}}
)",
                                n, h, left, right, modes));
}

Eigen::MatrixXd m_inverse_k(const Built& b) {
  return dense(b.system.problem.M).inverse() * dense(b.system.problem.K);
}

}  // namespace

TEST_CASE("cantilever: M^-1 K equals the seed's matrix A entry by entry", "[beam]") {
  const Built b = build("beam_cantilever");
  REQUIRE(b.system.problem.unknowns() == 50);
  const Eigen::MatrixXd A = seed_cantilever_matrix(50);  // times c = EI/(μh⁴) = 1
  const Eigen::MatrixXd B = m_inverse_k(b);
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) {
      INFO("entry (" << i + 1 << ", " << j + 1 << ")");
      CHECK(B(i, j) == Approx(A(i, j)).margin(1e-13));
    }
  // The physics note's statement: diag(1, ..., 1, 1/2)·A is symmetric.
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(50, 50);
  D(49, 49) = 0.5;
  CHECK(((D * A) - (D * A).transpose()).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("cantilever: eigenvalues equal the seed's nonsymmetric A (Eigen::EigenSolver)",
          "[beam]") {
  const Built b = build("beam_cantilever");
  const ModalResult r = solve(b);
  Eigen::EigenSolver<Eigen::MatrixXd> es(seed_cantilever_matrix(50), false);
  std::vector<double> seed;
  for (int i = 0; i < 50; ++i) {
    CHECK(std::abs(es.eigenvalues()(i).imag()) < 1e-12);
    seed.push_back(es.eigenvalues()(i).real());
  }
  std::sort(seed.begin(), seed.end());
  for (std::size_t j = 0; j < r.modes.size(); ++j) {
    INFO("mode " << j + 1);
    CHECK(std::abs(r.modes[j].eigenvalue - seed[j]) <= 1e-9 * seed[j]);
  }
}

TEST_CASE("cantilever converges at second order to the continuum roots", "[beam]") {
  // Clamp one spacing before node 1 and the tip at node n: L = n·h. With L = EI = μ = 1,
  // ω_k = (β_k L)² / L² · sqrt(EI/μ).
  const double beta_l[3] = {1.8751040687, 4.6940911330, 7.8547574382};
  std::vector<std::array<double, 3>> errors;
  for (int n : {50, 100, 200}) {
    const ModalResult r = solve(beam(n, 1.0 / n, "clamped", "free", 3));
    std::array<double, 3> e{};
    for (int k = 0; k < 3; ++k) {
      const double omega = std::sqrt(r.modes[k].eigenvalue);
      e[k] = std::abs(omega - beta_l[k] * beta_l[k]) / (beta_l[k] * beta_l[k]);
    }
    errors.push_back(e);
  }
  for (int k = 0; k < 3; ++k)
    for (std::size_t level = 0; level + 1 < errors.size(); ++level) {
      const double order = std::log2(errors[level][k] / errors[level + 1][k]);
      INFO("mode " << k + 1 << ", refinement " << level + 1 << ": order " << order);
      CHECK(order >= 1.9);
      CHECK(order <= 2.1);
    }
  CHECK(errors.back()[0] < 1e-4);
}

TEST_CASE("pinned-pinned beam: (2 - 2cos(j pi/(n+1)))^2 and the 5 -4 1 row", "[beam]") {
  const Built b = beam(40, 1.0, "pinned", "pinned");
  const Eigen::MatrixXd B = m_inverse_k(b);
  CHECK(B(0, 0) == Approx(5));
  CHECK(B(0, 1) == Approx(-4));
  CHECK(B(0, 2) == Approx(1));
  CHECK(B(39, 39) == Approx(5));
  const ModalResult r = solve(b);
  for (std::size_t j = 1; j <= r.modes.size(); ++j) {
    const double s = 2 - 2 * std::cos(j * std::numbers::pi / 41);
    CHECK(std::abs(r.modes[j - 1].eigenvalue - s * s) <= 1e-10 * s * s);
  }
}

TEST_CASE("beam: every end combination is symmetric and positive semi-definite", "[beam]") {
  const char* ends[3] = {"clamped", "pinned", "free"};
  for (const char* left : ends)
    for (const char* right : ends) {
      INFO(left << " - " << right);
      const Built b = beam(12, 0.5, left, right, 4);
      CHECK(asymmetry(b.system.problem.K) == 0.0);
      CHECK(smallest_relative_eigenvalue(b.system.problem.K) >= -1e-10);
      // Rigid motions: a free-free beam translates and rotates, a pinned-free one rotates.
      const ModalResult r = solve(b);
      const std::string l = left, rt = right;
      const int rigid = (l == "free" && rt == "free")                                          ? 2
                        : ((l == "free" && rt == "pinned") || (l == "pinned" && rt == "free")) ? 1
                                                                                               : 0;
      CHECK(r.zero_modes == rigid);
    }
  // Mirror images give the same spectrum.
  const ModalResult a = solve(beam(15, 1.0, "clamped", "free", 5));
  const ModalResult c = solve(beam(15, 1.0, "free", "clamped", 5));
  for (int k = 0; k < 5; ++k)
    CHECK(a.modes[k].eigenvalue == Approx(c.modes[k].eigenvalue).epsilon(1e-12));
}

TEST_CASE("beam: length and E, I stand for h and EI", "[beam]") {
  // A cantilever of n nodes spans n spacings (its support is one beyond node 1), a beam held at
  // both ends n + 1, a free-free one n - 1: the same K and M as the spacing written out.
  const struct {
    const char *left, *right;
    int intervals;
  } cases[] = {{"clamped", "free", 20}, {"pinned", "clamped", 21}, {"free", "free", 19}};
  for (const auto& c : cases) {
    INFO(c.left << " - " << c.right);
    const Built by_h = build_text(fmt::format(R"(
components:
  - {{type: beam_segment, name: beam, n: 20, EI: 2000, mu: 0.5, h: {}, left: {}, right: {}}}
)",
                                              2.0 / c.intervals, c.left, c.right));
    const Built by_length = build_text(fmt::format(R"(
components:
  - {{type: beam_segment, name: beam, n: 20, E: 2e11, I: 1e-8, mu: 0.5, length: 2, left: {}, right: {}}}
)",
                                                   c.left, c.right));
    CHECK((dense(by_h.system.problem.K) - dense(by_length.system.problem.K)).norm() <=
          1e-12 * dense(by_h.system.problem.K).norm());
    CHECK((dense(by_h.system.problem.M) - dense(by_length.system.problem.M)).norm() <=
          1e-15 * dense(by_h.system.problem.M).norm());
  }
  // In Hz: a 2 m steel cantilever's first frequency, 1.8751²/(2π L²)·√(EI/μ), at second order.
  const Built fine = build_text(R"(
components:
  - {type: beam_segment, name: beam, n: 200, E: 2e11, I: 1e-8, mu: 0.5, length: 2}
solver: {modes: 1}
)");
  const double f1 =
      1.8751040687 * 1.8751040687 / (2 * std::numbers::pi * 4) * std::sqrt(2000 / 0.5);
  CHECK(solve(fine).modes[0].frequency_hz == Approx(f1).epsilon(2e-3));
}

TEST_CASE("beam: E without I, or h with length, is refused", "[beam]") {
  CHECK_THROWS_WITH(build_text("components:\n  - {type: beam_segment, n: 5, E: 2e11}\n"),
                    Catch::Contains("give E [Pa] and I [m⁴] together"));
  CHECK_THROWS_WITH(
      build_text("components:\n  - {type: beam_segment, n: 5, EI: 3, E: 2e11, I: 1e-8}\n"),
      Catch::Contains("give EI or E and I, not both"));
  CHECK_THROWS_WITH(build_text("components:\n  - {type: beam_segment, n: 5, h: 1, length: 3}\n"),
                    Catch::Contains("give h (the node spacing) or length, not both"));
}
