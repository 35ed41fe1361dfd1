// Checks of the kirchhoff_plate plugin, run through the installed chladni exactly as a user
// would: `chladni run` on the example's scenarios at several lattice sizes, compared with
// A. W. Leissa, "Vibration of Plates", NASA SP-160 (1969), and with the measured order of
// convergence. Usage: plate_checks simply_supported|free|clamped|figures
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const double pi = 3.14159265358979323846;
int failures = 0;

void expect(bool ok, const std::string& what) {
  std::cout << (ok ? "  ok   " : "  FAIL ") << what << "\n";
  if (!ok) ++failures;
}

std::string read_text(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

// The scenario with its `plugins:` entry pointing at the plugin just built, wherever the build
// directory is.
fs::path prepared_scenario(const std::string& name) {
  std::string text = read_text(fs::path(PLATE_SCENARIOS) / (name + ".yaml"));
  const std::string shipped = "../build/libkirchhoff_plate.so";
  text.replace(text.find(shipped), shipped.size(), PLATE_PLUGIN);
  fs::create_directories(PLATE_WORK_DIR);
  const fs::path file = fs::path(PLATE_WORK_DIR) / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

int run_chladni(const std::string& args, const fs::path& log) {
  const std::string cmd =
      std::string(CHLADNI_EXE) + " run " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  if (status != 0) std::cout << read_text(log);
  return status;
}

// sqrt(eigenvalue) of every mode that is not a zero mode: the frequency parameter
// omega a^2 sqrt(rho h / D) for a = D = rho h = 1.
std::vector<double> frequency_parameters(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> out;
  while (std::getline(in, line)) {
    const double eigenvalue = std::stod(line.substr(line.find(',') + 1));
    if (eigenvalue > 1e-6) out.push_back(std::sqrt(eigenvalue));
  }
  return out;
}

std::vector<double> solve(const std::string& name, int n, int modes) {
  const fs::path scenario = prepared_scenario(name);
  const fs::path out = fs::path(PLATE_WORK_DIR) / (name + "_" + std::to_string(n));
  const std::string args = scenario.string() + " --set n=" + std::to_string(n) + " --modes " +
                           std::to_string(modes) + " --figures none --quiet --out " + out.string();
  if (run_chladni(args, out.string() + ".log") != 0) {
    expect(false, "chladni run " + args);
    return {};
  }
  return frequency_parameters(out / "eigenvalues.csv");
}

struct Study {
  std::vector<int> sizes;                   // nodes per side, each h half the one before
  std::vector<std::vector<double>> values;  // per size, per mode
};

Study converge(const std::string& name, std::vector<int> sizes, int modes) {
  Study s{std::move(sizes), {}};
  for (int n : s.sizes) s.values.push_back(solve(name, n, modes));
  return s;
}

// Prints the table and checks, for each reference mode: the finest error is below `tolerance`,
// the observed order log2(e(2h)/e(h)) is within [order_min, order_max], and the Richardson
// extrapolation (4 λ(h) − λ(2h)) / 3 is within `extrapolated_tolerance`.
void check_study(const Study& s, const std::vector<double>& reference, double tolerance,
                 double order_min, double order_max, double extrapolated_tolerance) {
  for (const auto& v : s.values)
    if (v.size() < reference.size()) return expect(false, "too few modes were computed");
  std::printf("  mode   reference");
  for (int n : s.sizes) std::printf("      n = %-4d", n);
  std::printf("   order  extrapolated\n");
  for (std::size_t k = 0; k < reference.size(); ++k) {
    const double fine = s.values.back()[k], coarse = s.values[s.values.size() - 2][k];
    const double order =
        std::log2(std::fabs(coarse - reference[k]) / std::fabs(fine - reference[k]));
    const double extrapolated = (4 * fine - coarse) / 3;
    std::printf("  %4zu %11.4f", k + 1, reference[k]);
    for (const auto& v : s.values) std::printf("  %12.4f", v[k]);
    std::printf("  %6.2f  %12.4f\n", order, extrapolated);
    const double err = std::fabs(fine - reference[k]) / reference[k];
    const double err_x = std::fabs(extrapolated - reference[k]) / reference[k];
    expect(err < tolerance,
           "mode " + std::to_string(k + 1) + ": relative error " + std::to_string(err));
    expect(order > order_min && order < order_max,
           "mode " + std::to_string(k + 1) + ": order " + std::to_string(order));
    expect(err_x < extrapolated_tolerance,
           "mode " + std::to_string(k + 1) + ": extrapolated error " + std::to_string(err_x));
  }
}

void simply_supported() {
  // Exact: pi^2 (m^2 + n^2) (Leissa eq. 4.20), here for (1,1), (1,2), (2,1), (2,2), (1,3), (3,1).
  const double p2 = pi * pi;
  const std::vector<double> exact{2 * p2, 5 * p2, 5 * p2, 8 * p2, 10 * p2, 10 * p2};
  check_study(converge("simply_supported_square_plate", {17, 33, 65}, 8), exact, 2e-3, 1.95, 2.05,
              2e-5);
}

void free_plate() {
  // Completely free square plate, nu = 0.3. Converged values (Gorman's superposition method and
  // high-order Ritz solutions agree to 4 digits); Leissa's Table 4.72 values (13.49, 19.79,
  // 24.43, 35.02, 35.02, 61.53, 61.53) are Ritz upper bounds from few terms, 0.2-1 % high.
  const std::vector<double> reference{13.468, 19.596, 24.270, 34.801, 34.801, 61.093, 61.093};
  check_study(converge("free_square_plate", {17, 33, 65}, 12), reference, 5e-3, 1.7, 2.3, 1e-3);
}

void clamped() {
  // Clamped square plate: Leissa Table 4.23 gives 35.99, 73.41, 73.41, 108.27; the converged
  // values are 35.985, 73.394, 73.394, 108.22.
  const std::vector<double> reference{35.985, 73.394, 73.394, 108.22};
  check_study(converge("clamped_square_plate", {17, 33, 65}, 6), reference, 1e-2, 1.7, 2.3, 1e-3);
}

// The shipped scenario as a user runs it: its `plugins:` path is relative to the scenario.
void figures() {
  const fs::path shipped = fs::path(PLATE_SCENARIOS) / "free_square_plate.yaml";
  const bool usual_layout =
      fs::weakly_canonical(fs::path(PLATE_SCENARIOS) / "../build/libkirchhoff_plate.so") ==
      fs::weakly_canonical(PLATE_PLUGIN);
  const fs::path scenario = usual_layout ? shipped : prepared_scenario("free_square_plate");
  const fs::path out = fs::path(PLATE_WORK_DIR) / "free_square_plate_figures";
  fs::remove_all(out);
  expect(run_chladni(scenario.string() + " --set n=41 --quiet --out " + out.string(),
                     out.string() + ".log") == 0,
         "chladni run " + scenario.string());
  expect(fs::exists(out / "index.html"), "the gallery was written");
  std::size_t pngs = 0;
  if (fs::exists(out / "figures"))
    for (const auto& e : fs::directory_iterator(out / "figures"))
      pngs += e.path().extension() == ".png";
  expect(pngs >= 15, "the Chladni figures were drawn (" + std::to_string(pngs) + " PNGs)");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "simply_supported")
    simply_supported();
  else if (what == "free")
    free_plate();
  else if (what == "clamped")
    clamped();
  else if (what == "figures")
    figures();
  else {
    std::cerr << "usage: plate_checks simply_supported|free|clamped|figures\n";
    return 2;
  }
  std::cout << (failures ? "FAILED\n" : "passed\n");
  return failures ? 1 : 0;
}
