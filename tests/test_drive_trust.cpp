// Driven response answers checked against independent closed forms and solves: the phase
// convention (a 1-DOF oscillator), the drive point's phase below resonance.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "chladni/drive_run.hpp"
#include "support.hpp"

using namespace chladni;
using namespace chladni::test;
using std::numbers::pi;

namespace {

double phase_degrees(std::complex<double> z) { return std::arg(z) * 180 / pi; }

DriveSpec range_drive(double fx, double fy, FrequencyRange range, const std::string& method) {
  DriveSpec d;
  d.at = std::pair{fx, fy};
  d.range = range;
  d.method = method;
  return d;
}

}  // namespace

TEST_CASE("phase convention: a 1-DOF oscillator lags its force below resonance", "[drive][phase]") {
  // One free node: K = k, M = m, and the closed form x = f / (k(1 + 2iζ) − ω²m).
  const Solved s = solve_text(R"(
nodes: {sheet: {type: lattice, nx: 1, ny: 1}}
components: [{type: membrane_patch, on: sheet}]
solver: {modes: 1}
)");
  const Model model = build_model(s.scenario, builtin_registry());
  const double k = s.system.problem.K.coeff(0, 0), m = s.system.problem.M.coeff(0, 0);
  const double zeta = 0.01, f_res = std::sqrt(k / m) / (2 * pi);
  for (const char* method : {"direct"}) {
    DriveSpec d = range_drive(0.5, 0.5, {0.05 * f_res, 0.5 * f_res, 3}, method);
    d.damping.zeta = zeta;
    d.probes = {{0.5, 0.5}};
    const DriveOutcome o = compute_drive(d, model.nodes, s.system.problem, s.modal);
    for (Eigen::Index r = 0; r < o.frf->values.rows(); ++r) {
      const double w = 2 * pi * o.frf->frequencies_hz[static_cast<std::size_t>(r)];
      const std::complex<double> exact = 1.0 / (k * std::complex<double>(1, 2 * zeta) - w * w * m);
      INFO(method << " at " << w << " rad/s");
      CHECK(phase_degrees(exact) < 0);  // lag: Re(x e^{iωt}) peaks after the force does
      for (Eigen::Index p = 0; p < 2; ++p) {
        CHECK(std::abs(o.frf->values(r, p) - exact) <= 1e-12 * std::abs(exact));
        CHECK(phase_degrees(o.frf->values(r, p)) == Approx(phase_degrees(exact)).epsilon(1e-9));
      }
    }
  }
}

TEST_CASE("below the first resonance the drive point and a probe lag the force", "[drive][phase]") {
  const Solved s = solve_file("scenarios/seed/membrane_fixed_50.yaml");
  const Model model = build_model(s.scenario, builtin_registry());
  const double f1 = s.modal.modes[0].frequency_hz;
  for (const char* method : {"direct", "modal"}) {
    DriveSpec d = range_drive(0.3, 0.7, {0.2 * f1, 0.5 * f1, 4}, method);
    d.probes = {{0.5, 0.5}};
    const DriveOutcome o = compute_drive(d, model.nodes, s.system.problem, s.modal);
    for (Eigen::Index r = 0; r < o.frf->values.rows(); ++r)
      for (Eigen::Index p = 0; p < 2; ++p) {
        const double phase = phase_degrees(o.frf->values(r, p));
        INFO(method << ", " << o.frf->points[static_cast<std::size_t>(p)] << " at "
                    << o.frf->frequencies_hz[static_cast<std::size_t>(r)] << " Hz: " << phase);
        // Every mode is driven below its resonance, so every term lags by less than 90°.
        CHECK(phase < 0);
        CHECK(phase > -90);
      }
  }
}
