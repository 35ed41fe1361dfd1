// The spring-mass string of seed §2 against its closed forms.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "physics_scenarios.hpp"

using namespace chladni;
using namespace chladni::physics_test;

namespace {

void check_closed_form(const ModalResult& r, double (*exact)(int, int), int n) {
  REQUIRE(r.modes.size() >= 10);
  for (std::size_t j = 1; j <= r.modes.size(); ++j) {
    const double want = exact(static_cast<int>(j), n);
    INFO("mode " << j << ": " << r.modes[j - 1].eigenvalue << " vs " << want);
    CHECK(std::abs(r.modes[j - 1].eigenvalue - want) <= 1e-10 * want);
    CHECK(r.modes[j - 1].multiplicity == 1);
  }
}

double string_fixed_fixed(int j, int n) { return 2 - 2 * std::cos(j * std::numbers::pi / (n + 1)); }
double string_fixed_free(int j, int n) {
  return 2 - 2 * std::cos((2 * j - 1) * std::numbers::pi / (2 * n + 1));
}

}  // namespace

TEST_CASE("string fixed at both ends: lambda_j = 2 - 2cos(j pi/(n+1))", "[string]") {
  const Built b = build("string_fixed");
  REQUIRE(b.system.problem.unknowns() == 100);
  check_closed_form(solve(b), string_fixed_fixed, 100);
}

TEST_CASE("string with a free end: lambda_j = 2 - 2cos((2j-1) pi/(2n+1))", "[string]") {
  const Built b = build("string_free_end");
  check_closed_form(solve(b), string_fixed_free, 100);
}

TEST_CASE("string: -M^-1 K is the seed's matrix c*A of Appendix B", "[string]") {
  for (const char* right : {"fixed", "free"}) {
    const Built b = build_text(std::string(R"(
parameters: {Fs: 3, m: 2, d: 0.5}
components:
  - {type: string, name: s, n: 7, Fs: $Fs, m: $m, d: $d, right: )") +
                               right + "}\n");
    const Eigen::MatrixXd K = dense(b.system.problem.K), M = dense(b.system.problem.M);
    const double c = 3.0 / (2 * 0.5);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(7, 7);  // seed: sptoeplitz([-2 1 0...])
    for (int i = 0; i < 7; ++i) {
      A(i, i) = -2;
      if (i + 1 < 7) A(i, i + 1) = A(i + 1, i) = 1;
    }
    if (std::string(right) == "free") A(6, 6) = -1;  // seed: oneDMat(n,n) = -2 + typeProblem
    CHECK((-M.inverse() * K - c * A).cwiseAbs().maxCoeff() <= 1e-14 * c);
    CHECK(M.isDiagonal());
  }
}

TEST_CASE("string: K is symmetric positive semi-definite, both ends free has a zero mode",
          "[string]") {
  for (const char* stem : {"string_fixed", "string_free_end"}) {
    const Built b = build(stem);
    CHECK(asymmetry(b.system.problem.K) == 0.0);
    CHECK(smallest_relative_eigenvalue(b.system.problem.K) >= -1e-10);
  }
  const Built free = build_text(R"(
components:
  - {type: string, name: s, n: 40, left: free, right: free}
solver: {modes: 4}
)");
  const ModalResult r = solve(free);
  CHECK(r.modes[0].zero_mode);
  CHECK(r.zero_modes == 1);
  // The free-free chain is the Neumann Laplacian: 2 - 2cos(j pi/n).
  for (int j = 1; j < 4; ++j)
    CHECK(std::abs(r.modes[j].eigenvalue - (2 - 2 * std::cos(j * std::numbers::pi / 40))) <=
          1e-10 * r.modes[j].eigenvalue);
}
