// Run-time modules (plugin_loader.hpp): a module's backend is known by its file name before the
// module is opened, and the module is opened only when that backend is chosen or listed. The
// fixture plugin "good" (backend fixture_dense, component fixture_ground_springs) serves as a
// module under module file names.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "chladni/plugin_loader.hpp"
#include "chladni/study_sections.hpp"
#include "harness.hpp"
#include "register_builtin.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace chladni;
using chladni::test::CliRun;
using chladni::test::run_chladni;

namespace {

std::string fixture(const std::string& name) {
  return std::string(CHLADNI_FIXTURE_PLUGIN_DIR) + "/libchladni_fixture_" + name + ".so";
}

Registry builtins() {
  Registry r;
  register_builtin(r);
  return r;
}

// Per process, so that test runs of several build trees at once do not share files.
// A fresh folder inside the test case's own (harness.hpp).
fs::path module_scratch_dir(const std::string& name) {
  const fs::path dir = chladni::test::test_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A modules folder: the "good" fixture as the module of fixture_dense, and the "throws" fixture
// as the module of a backend `broken`.
fs::path modules_dir(const std::string& name) {
  const fs::path dir = module_scratch_dir(name);
  fs::copy_file(fixture("good"), dir / "libchladni_backend_fixture_dense.so");
  fs::copy_file(fixture("throws"), dir / "libchladni_backend_broken.so");
  write(dir / "README.txt", "not a module\n");
  return dir;
}

const char* kSheet = R"(nodes:
  sheet: {type: lattice, nx: 6, ny: 6}
components:
  - type: membrane_patch
    on: sheet
)";

}  // namespace

TEST_CASE("a module's file name says which backend it provides", "[modules]") {
  CHECK(module_backend_name("libchladni_backend_slepc.so") == "slepc");
  CHECK(module_backend_name("/a/b/libchladni_backend_my_solver.so") == "my_solver");
  CHECK(module_backend_name("libchladni_backend_.so").empty());
  CHECK(module_backend_name("libchladni_mpi.so").empty());
  CHECK(module_backend_name("libchladni_backend_slepc.so.1").empty());
  CHECK(module_backend_name("libgood.so").empty());
}

TEST_CASE("a module's backend is known by name and opened only when it is chosen", "[modules]") {
  const fs::path dir = modules_dir("lazy");
  const std::string file = (dir / "libchladni_backend_fixture_dense.so").string();
  Registry r = builtins();
  const auto backends = r.backends().size();
  PluginLoader loader;
  loader.add_modules(dir.string(), r);
  // Known, not opened: nothing registered, nothing loaded.
  CHECK(loader.loaded().empty());
  CHECK(r.backends().size() == backends);
  CHECK_FALSE(r.find_backend("fixture_dense"));
  CHECK_FALSE(r.find_component("fixture_ground_springs"));
  REQUIRE(r.module_backend("fixture_dense"));
  CHECK(r.module_backend("fixture_dense")->file == file);
  CHECK(r.backend_names() ==
        std::vector<std::string>{"cholmod_lanczos", "dense", "broken", "fixture_dense"});

  // An unknown name's did-you-mean offers the modules' backends.
  LoadOptions typo;
  typo.backend = "fixture_dens";
  CHECK_THROWS_WITH(
      load_scenario_text(kSheet, "s.yaml", r, with_study_sections(typo)),
      Catch::Contains("unknown backend 'fixture_dens'; did you mean "
                      "'fixture_dense'? (valid: cholmod_lanczos, eigen, dense, broken, "
                      "fixture_dense)"));
  // Loading a scenario does not open a module: the caller does, first.
  LoadOptions chosen;
  chosen.backend = "fixture_dense";
  CHECK_THROWS_WITH(load_scenario_text(kSheet, "s.yaml", r, with_study_sections(chosen)),
                    Catch::Contains("backend 'fixture_dense' is in the run-time module '" + file +
                                    "', which was not opened"));

  CHECK_FALSE(loader.open_backend_module("eigen", r));    // built in
  CHECK_FALSE(loader.open_backend_module("nothing", r));  // unknown
  CHECK(loader.loaded().empty());
  CHECK(loader.open_backend_module("fixture_dense", r));
  REQUIRE(r.find_backend("fixture_dense"));
  CHECK(r.find_backend("fixture_dense")->origin == file);
  CHECK(r.find_component("fixture_ground_springs"));  // a module may bring components too
  CHECK_FALSE(r.module_backend("fixture_dense"));
  REQUIRE(loader.loaded().size() == 1);
  CHECK(loader.loaded()[0].module);
  CHECK(loader.loaded()[0].file == file);
  CHECK_FALSE(loader.open_backend_module("fixture_dense", r));  // once
  CHECK(r.backend_names() ==
        std::vector<std::string>{"cholmod_lanczos", "dense", "fixture_dense", "broken"});
  const Scenario sc = load_scenario_text(kSheet, "s.yaml", r, with_study_sections(chosen));
  CHECK(sc.solver.backend == "fixture_dense");
}

TEST_CASE("a module that fails is one clear error, and the others still open", "[modules]") {
  const fs::path dir = modules_dir("failing");
  fs::copy_file(fixture("good"), dir / "libchladni_backend_promised.so");
  Registry r = builtins();
  PluginLoader loader;
  loader.add_modules(dir.string(), r);
  const std::string promised = (dir / "libchladni_backend_promised.so").string();
  CHECK_THROWS_WITH(loader.open_backend_module("promised", r),
                    "plugin '" + promised +
                        "' is the module of backend 'promised' by its name, but registers no "
                        "such backend");
  CHECK_FALSE(r.find_backend("fixture_dense"));  // all or nothing
  const auto failures = loader.open_all_modules(r);
  REQUIRE(failures.size() == 2);
  CHECK_THAT(failures[0],
             Catch::Contains("libchladni_backend_broken.so' failed while registering"));
  CHECK_THAT(failures[1], Catch::Contains("registers no such backend"));
  CHECK(r.find_backend("fixture_dense"));
  CHECK_THROWS_WITH(loader.add_modules("/nonexistent/modules", r),
                    "plugin '/nonexistent/modules' not found");
}

TEST_CASE("solver.backend is read before the scenario is loaded", "[modules]") {
  const fs::path dir = module_scratch_dir("scenario_backend");
  write(dir / "a.yaml", std::string(kSheet) + "solver:\n  modes: 2\n  backend: slepc\n");
  write(dir / "b.yaml", kSheet);
  write(dir / "c.yaml", "solver: [not, a, map]\n");
  write(dir / "d.yaml", "{{{ not yaml\n");
  const auto a = scenario_backend((dir / "a.yaml").string());
  REQUIRE(a);
  CHECK(a->name == "slepc");
  CHECK(a->mark.line == 8);
  CHECK(a->mark.column == 12);
  CHECK_FALSE(scenario_backend((dir / "b.yaml").string()));
  CHECK_FALSE(scenario_backend((dir / "c.yaml").string()));
  CHECK_FALSE(scenario_backend((dir / "d.yaml").string()));
  CHECK_FALSE(scenario_backend((dir / "missing.yaml").string()));
}

TEST_CASE("chladni opens the module of the chosen backend, and lists every module",
          "[modules][cli]") {
  const fs::path dir = modules_dir("cli");
  const std::string env = "CHLADNI_MODULE_PATH=" + dir.string();
  const fs::path work = module_scratch_dir("cli_work");
  write(work / "eigen.yaml", std::string(kSheet) + "solver: {modes: 4}\n");
  write(work / "dense.yaml", std::string(kSheet) + "solver: {modes: 4, backend: fixture_dense}\n");
  write(work / "broken.yaml", std::string(kSheet) + "solver: {modes: 4, backend: broken}\n");

  // The broken module is never opened on eigen, nor on another module's backend.
  const std::string out = " --figures none --out " + (work / "out").string();
  const CliRun eigen = run_chladni("run " + (work / "eigen.yaml").string() + out + "_eigen", env);
  CHECK(eigen.code == 0);
  const CliRun fixture_dense =
      run_chladni("run " + (work / "dense.yaml").string() + out + "_dense", env);
  CHECK(fixture_dense.code == 0);
  CHECK_THAT(fixture_dense.output(), Catch::Contains("results:"));
  const CliRun by_option =
      run_chladni("check " + (work / "eigen.yaml").string() + " --backend fixture_dense", env);
  CHECK(by_option.code == 0);
  CHECK_THAT(by_option.output(), Catch::Contains("with backend 'fixture_dense'"));

  // A module that fails is an input error where the backend was chosen.
  const CliRun broken = run_chladni("check " + (work / "broken.yaml").string(), env);
  CHECK(broken.code == 2);
  CHECK_THAT(broken.output(), Catch::StartsWith((work / "broken.yaml").string() +
                                                ":6:29: error: solver.backend: plugin '" +
                                                (dir / "libchladni_backend_broken.so").string() +
                                                "' failed while registering"));
  const CliRun broken_option =
      run_chladni("check " + (work / "eigen.yaml").string() + " --backend broken", env);
  CHECK(broken_option.code == 2);
  CHECK_THAT(broken_option.output(),
             Catch::StartsWith("<command line>: error: --backend: plugin '"));
  const CliRun typo =
      run_chladni("check " + (work / "eigen.yaml").string() + " --backend brokn", env);
  CHECK(typo.code == 2);
  CHECK_THAT(typo.output(),
             Catch::Contains("did you mean 'broken'? (valid: cholmod_lanczos, eigen, dense, "));

  // list opens every module, shows where each backend comes from, and names the one that fails.
  const CliRun list = run_chladni("list", env);
  CHECK(list.code == 0);
  const std::string module = (dir / "libchladni_backend_fixture_dense.so").string();
  CHECK_THAT(list.output(), Catch::Contains("fixture_dense [module " + module + "]"));
  CHECK_THAT(list.output(), Catch::Contains("fixture_good 1.2.3 [module " + module + "]"));
  CHECK_THAT(list.output(),
             Catch::Contains("libchladni_backend_broken.so' failed while registering"));
  CHECK_THAT(list.output(), Catch::Contains("its backend is not listed"));
  const CliRun json = run_chladni("list --json", env + " CHLADNI_MODULE_PATH=" + module);
  CHECK(json.code == 0);
  CHECK_THAT(json.output(), Catch::Contains("\"origin\": \"" + module + "\""));

  const CliRun none = run_chladni("list", "CHLADNI_MODULE_PATH=/nonexistent");
  CHECK(none.code == 2);
  CHECK(none.output() == "chladni: plugin '/nonexistent' not found (from CHLADNI_MODULE_PATH)\n");
}
