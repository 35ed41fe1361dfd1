// Differential test: random valid scenarios (lattices of 3-30 nodes a side with each edge fixed
// or free, anchor springs of stiffness 1e-6...1e15 at random node sets, strings, beams, rings,
// the fabric with its wire), each solved by the `eigen` backend and checked against
//   - the `dense` backend's full spectrum (to its own accuracy, ε·‖K‖/min Mᵢᵢ in absolute terms),
//   - Sylvester counts from an independent dense LDLᵀ bracketing every reported eigenvalue,
//   - the zero modes the scenario must have, known from how it is held (not computed),
//   - the completeness check's verdict.
// The same scenarios once more with spectrum slicing (solver.options.method: slicing).
// CHLADNI_DIFFERENTIAL_SEED=S replays one scenario; CHLADNI_DIFFERENTIAL_CASES=N sets the count.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <random>

#include "dense_reference.hpp"
#include "support.hpp"

using namespace chladni;
using namespace chladni::test;

namespace {

struct Generated {
  std::string yaml;
  int zero_modes = 0;  ///< rigid-body modes of the scenario, from its supports
};

class ScenarioGenerator {
 public:
  explicit ScenarioGenerator(std::uint64_t seed) : rng_(seed) {}

  Generated make() {
    Generated g;
    int unknowns = sheet(g);
    if (chance(0.25)) unknowns += string(g);
    if (chance(0.25)) unknowns += beam(g);
    if (chance(0.2)) unknowns += ring(g);
    const int modes = integer(1, std::min(25, unknowns - 1));
    g.yaml += fmt::format("solver: {{modes: {}, seed: {}}}\n", modes, integer(1, 1000));
    return g;
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<>(0, 1)(rng_) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<>(lo, hi)(rng_); }
  double log_uniform(double lo, double hi) {
    return std::exp(std::uniform_real_distribution<>(std::log(lo), std::log(hi))(rng_));
  }
  std::string end(const char* a, const char* b) { return chance(0.5) ? a : b; }

  /// A sheet, possibly with a wire on its boundary, and anchor springs; its unknowns.
  int sheet(Generated& g) {
    int nx = integer(3, 30), ny = integer(3, 30);
    while (nx * ny > 420) (nx > ny ? nx : ny) -= 1;  // keeps the dense reference quick
    const bool wire = chance(0.2);
    g.yaml = fmt::format("nodes:\n  sheet: {{type: lattice, nx: {}, ny: {}, spacing: {:.4g}}}\n",
                         nx, ny, log_uniform(0.01, 1));
    g.yaml += fmt::format(
        "components:\n  - type: membrane_patch\n    on: sheet\n"
        "    Fs: {:.6g}\n    m: {:.6g}\n",
        log_uniform(0.1, 10), log_uniform(0.1, 10));
    bool held = false;
    for (const char* edge : {"left", "right", "bottom", "top"}) {
      const bool fixed = !wire && chance(0.3);
      held |= fixed;
      g.yaml += fmt::format("    {}: {}\n", edge, fixed ? "fixed" : "free");
    }
    if (wire) {
      g.yaml += "    boundary_nodes: external\n  - type: closed_wire\n    path: sheet.boundary\n";
      g.yaml += fmt::format("    EI: {:.6g}\n    mu: {:.6g}\n    h: 1\n", log_uniform(1e-3, 1e3),
                            log_uniform(0.1, 10));
    } else if (!held && chance(0.3)) {
      g.yaml += fmt::format("    corner_ties: {}\n", integer(1, 2));
      held = true;
    }
    const int anchors = integer(0, 2);
    for (int a = 0; a < anchors; ++a) held |= anchor(g, nx, ny);
    // An interior-free sheet with nothing holding it has one rigid mode (up and down); with the
    // wire, the sheet and wire move as one.
    if (!held) g.zero_modes += 1;
    return nx * ny;
  }

  /// An anchor_spring at a random node set; whether it holds anything.
  bool anchor(Generated& g, int nx, int ny) {
    const int choice = integer(0, 3);
    std::string at;
    if (choice == 0) at = "sheet.corners";
    if (choice == 1) at = chance(0.5) ? "sheet.boundary" : "sheet.left";
    if (choice == 2) {
      std::vector<int> picks;
      for (int k = integer(1, 4); k > 0; --k) picks.push_back(integer(1, nx * ny));
      at = fmt::format("{{set: sheet, indices: [{}]}}", fmt::join(picks, ", "));
    }
    if (choice == 3) {
      const int v = integer(1, std::max(1, std::min(nx, ny) - 2));
      at = fmt::format("{{set: sheet, per_edge: {}, placement: {}}}", v,
                       chance(0.5) ? "seed" : "symmetric");
    }
    g.yaml +=
        fmt::format("  - type: anchor_spring\n    name: anchor{}\n    at: {}\n    k: {:.6g}\n",
                    ++anchors_, at, log_uniform(1e-6, 1e15));
    return true;
  }

  int string(Generated& g) {
    const int n = integer(3, 40);
    const std::string l = end("fixed", "free"), r = end("fixed", "free");
    g.yaml += fmt::format(
        "  - type: string\n    n: {}\n    Fs: {:.6g}\n    m: {:.6g}\n"
        "    left: {}\n    right: {}\n",
        n, log_uniform(0.1, 10), log_uniform(0.1, 10), l, r);
    if (l == "free" && r == "free") g.zero_modes += 1;
    return n;
  }

  int beam(Generated& g) {
    const int n = integer(4, 40);
    const char* ends[] = {"clamped", "pinned", "free"};
    const std::string l = ends[integer(0, 2)], r = ends[integer(0, 2)];
    g.yaml += fmt::format(
        "  - type: beam_segment\n    n: {}\n    EI: {:.6g}\n    mu: {:.6g}\n"
        "    left: {}\n    right: {}\n",
        n, log_uniform(0.1, 10), log_uniform(0.1, 10), l, r);
    // Free-free: translation and rotation; pinned-free: rotation about the pin.
    const int supports = (l == "clamped"  ? 2
                          : l == "pinned" ? 1
                                          : 0) +
                         (r == "clamped"  ? 2
                          : r == "pinned" ? 1
                                          : 0);
    g.zero_modes += std::max(0, 2 - supports);
    return n;
  }

  int ring(Generated& g) {
    const int n = integer(4, 40);
    g.yaml += fmt::format(
        "  - type: closed_wire\n    name: ring\n    n: {}\n    EI: {:.6g}\n    mu: {:.6g}\n", n,
        log_uniform(0.1, 10), log_uniform(0.1, 10));
    g.zero_modes += 1;  // the ring translating as a whole
    return n;
  }

  std::mt19937_64 rng_;
  int anchors_ = 0;
};

std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v ? std::strtoull(v, nullptr, 10) : fallback;
}

/// The scenario with spectrum slicing in slices of a few modes (the generator's models ask for
/// at most 25), so that each solve crosses several slice ends.
std::string with_slicing(std::string yaml) {
  const auto at = yaml.rfind("}\n");
  return yaml.insert(at, ", options: {method: slicing, slice_modes: 4}");
}

void check_scenario(std::uint64_t seed, bool slicing = false) {
  const Generated g = ScenarioGenerator(seed).make();
  const std::string yaml = slicing ? with_slicing(g.yaml) : g.yaml;
  INFO("replay with CHLADNI_DIFFERENTIAL_SEED=" << seed << "\n" << yaml);
  const Solved s = solve_text(yaml);
  const GeneralizedProblem& p = s.system.problem;
  const ModalResult& m = s.modal;
  REQUIRE(m.solver.status == SolveStatus::Converged);
  CHECK(m.completeness.status == "verified");
  // Zero modes beyond the reported ones are not counted.
  CHECK(m.zero_modes == std::min<int>(g.zero_modes, static_cast<int>(m.modes.size())));
  const Eigen::VectorXd exact = dense_spectrum(p);
  const double m_min = p.M.diagonal().minCoeff();
  const double rounding = 1e4 * std::numeric_limits<double>::epsilon() * m.k_norm / m_min;
  for (std::size_t i = 0; i < m.modes.size(); ++i) {
    const double got = m.modes[i].eigenvalue, want = exact[static_cast<Eigen::Index>(i)];
    CAPTURE(i, got, want);
    CHECK(std::fabs(got - want) <= 1e-8 * std::fabs(want) + rounding);
    if (m.modes[i].zero_mode) continue;
    // An eigenvalue lies in [λ(1 − δ), λ(1 + δ)]: one more below the upper end than the lower.
    const double delta = 1e-7 * got;
    CHECK(dense_count(p, got - delta) <= static_cast<long long>(i));
    CHECK(dense_count(p, got + delta) >= static_cast<long long>(i) + 1);
  }
  CHECK(dense_count(p, m.completeness.shift) == m.completeness.count_below_shift);
}

}  // namespace

TEST_CASE("differential: random scenarios agree with dense, inertia and their supports",
          "[differential]") {
  if (const char* one = std::getenv("CHLADNI_DIFFERENTIAL_SEED")) {
    check_scenario(std::strtoull(one, nullptr, 10));
    return;
  }
  const std::uint64_t cases = env_or("CHLADNI_DIFFERENTIAL_CASES", 300);
  for (std::uint64_t seed = 1; seed <= cases; ++seed) check_scenario(seed);
}

TEST_CASE("differential: random scenarios solved by spectrum slicing agree too",
          "[differential][slicing]") {
  if (const char* one = std::getenv("CHLADNI_DIFFERENTIAL_SEED")) {
    check_scenario(std::strtoull(one, nullptr, 10), true);
    return;
  }
  const std::uint64_t cases = env_or("CHLADNI_DIFFERENTIAL_CASES", 100);
  for (std::uint64_t seed = 1; seed <= cases; ++seed) check_scenario(seed, true);
}
