// The seed's §3 fabric sheet: every variant against its closed form or an independent dense
// solve, through the real loader, assembler and backends.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "support.hpp"

using namespace chladni;
using namespace chladni::test;
using std::numbers::pi;

namespace {

// 1-D spectra of the spring chain: fixed-fixed 2-2cos(iπ/(n+1)), fixed-free
// 2-2cos((2i-1)π/(2n+1)), free-free 2-2cos(iπ/n) with i = 0..n-1.
std::vector<double> fixed_fixed(int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i) v.push_back(2 - 2 * std::cos(i * pi / (n + 1)));
  return v;
}
std::vector<double> fixed_free(int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i) v.push_back(2 - 2 * std::cos((2 * i - 1) * pi / (2 * n + 1)));
  return v;
}
std::vector<double> free_free(int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(2 - 2 * std::cos(i * pi / n));
  return v;
}

void check_against(const Solved& s, const std::vector<double>& exact_all, double tol) {
  const auto exact = lowest(exact_all, s.modal.modes.size());
  REQUIRE(s.modal.modes.size() == exact.size());
  for (std::size_t k = 0; k < exact.size(); ++k) {
    INFO("mode " << k + 1 << ": " << s.modal.modes[k].eigenvalue << " vs " << exact[k]);
    if (exact[k] == 0)
      CHECK(s.modal.modes[k].zero_mode);
    else
      CHECK(relative_error(s.modal.modes[k].eigenvalue, exact[k]) <= tol);
  }
}

}  // namespace

TEST_CASE("fixed-edge membrane (type 0) matches 4-2cos(iπ/(n+1))-2cos(jπ/(k+1))", "[membrane]") {
  SECTION("50 x 50") {
    check_against(solve_file("scenarios/seed/membrane_fixed_50.yaml"),
                  sum_spectrum(fixed_fixed(50), fixed_fixed(50)), 1e-10);
  }
  SECTION("150 x 150") {
    check_against(solve_file("scenarios/seed/membrane_fixed_150.yaml"),
                  sum_spectrum(fixed_fixed(150), fixed_fixed(150)), 1e-10);
  }
  SECTION("90 across, 210 up") {
    check_against(solve_file("scenarios/seed/membrane_fixed_90x210.yaml"),
                  sum_spectrum(fixed_fixed(90), fixed_fixed(210)), 1e-10);
  }
}

TEST_CASE("one loose edge (type 1) matches 4-2cos(iπ/(n+1))-2cos((2j-1)π/(2k+1))", "[membrane]") {
  check_against(solve_file("scenarios/seed/membrane_one_loose_edge_50.yaml"),
                sum_spectrum(fixed_fixed(50), fixed_free(50)), 1e-10);
}

TEST_CASE("a free sheet has one zero mode and the free-free spectrum", "[membrane]") {
  const Solved s = solve_file("scenarios/seed/membrane_free_50.yaml");
  REQUIRE(s.modal.modes[0].zero_mode);
  CHECK(s.modal.modes[0].eigenvalue == 0.0);
  CHECK(s.modal.modes[0].frequency_hz == 0.0);
  CHECK(s.modal.zero_modes == 1);
  CHECK_FALSE(s.modal.modes[1].zero_mode);
  // The zero mode is the rigid translation: constant over the sheet.
  const Eigen::VectorXd x = s.modal.vectors.col(0);
  CHECK((x.array() - x.mean()).abs().maxCoeff() <= 1e-8 * x.cwiseAbs().maxCoeff());
  check_against(s, sum_spectrum(free_free(50), free_free(50)), 1e-9);
}

TEST_CASE("fixed corners (type 2): modes 2 and 3 are an exact pair", "[membrane]") {
  const Solved s = solve_file("scenarios/seed/membrane_fixed_corners_50.yaml");
  CHECK(s.modal.modes[1].multiplicity == 2);
  CHECK(s.modal.modes[2].cluster == s.modal.modes[1].cluster);
  CHECK(relative_error(s.modal.modes[1].eigenvalue, s.modal.modes[2].eigenvalue) < 1e-10);
  CHECK(s.modal.modes[0].multiplicity == 1);
  CHECK(s.modal.zero_modes == 0);
}

TEST_CASE("the seed's 'loose' sheet (type 3) keeps one corner spring, so K is nonsingular",
          "[membrane]") {
  const Solved s = solve_file("scenarios/seed/membrane_loose_50.yaml");
  CHECK(s.modal.zero_modes == 0);
  CHECK(s.modal.modes[0].eigenvalue > 1e-6);
  // The corner rows have diagonal 3, exactly as the seed's code builds them.
  const auto& K = s.system.problem.K;
  CHECK(K.coeff(0, 0) == Approx(3.0));
  CHECK(K.coeff(1, 1) == Approx(3.0));
  CHECK(K.coeff(51, 51) == Approx(4.0));
}

TEST_CASE("the assembled K is exactly symmetric for every seed membrane", "[membrane]") {
  for (const char* f : {"membrane_fixed_50", "membrane_one_loose_edge_50",
                        "membrane_fixed_corners_50", "membrane_loose_50", "membrane_free_50"}) {
    const Scenario sc = load_scenario(source_path(std::string("scenarios/seed/") + f + ".yaml"),
                                      builtin_registry());
    const AssembledSystem sys = assemble(build_model(sc, builtin_registry()));
    INFO(f);
    CHECK(sys.asymmetry == 0.0);
    const SparseMatrix d = SparseMatrix(sys.problem.K.transpose()) - sys.problem.K;
    CHECK(d.norm() == 0.0);
  }
}

TEST_CASE("set overrides a named parameter: c = Fs/(m d) scales every eigenvalue", "[membrane]") {
  LoadOptions opts;
  opts.set = {{"Fs", "2.5"}};
  const Solved base = solve_file("scenarios/seed/membrane_fixed_corners_50.yaml");
  const Solved scaled = solve_file("scenarios/seed/membrane_fixed_corners_50.yaml", opts);
  for (std::size_t k = 0; k < base.modal.modes.size(); ++k)
    CHECK(relative_error(scaled.modal.modes[k].eigenvalue, 2.5 * base.modal.modes[k].eigenvalue) <
          1e-10);
}
