// Run-time plugins: loading the fixture plugins of tests/plugins/, every way loading can fail
// (with its exact message), scenario-listed plugins and the command line.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "chladni/plugin_api.hpp"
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

std::string plugin_fixture(const std::string& name) {
  return std::string(CHLADNI_FIXTURE_PLUGIN_DIR) + "/libchladni_fixture_" + name + ".so";
}

Registry plugin_builtins() {
  Registry r;
  register_builtin(r);
  return r;
}

std::string load_error(const std::string& file) {
  Registry r = plugin_builtins();
  const auto components = r.components().size(), backends = r.backends().size();
  PluginLoader loader;
  try {
    loader.load(file, r);
  } catch (const PluginError& e) {
    // A plugin that fails leaves the registry as it was.
    CHECK(r.components().size() == components);
    CHECK(r.backends().size() == backends);
    CHECK(loader.loaded().empty());
    return e.what();
  }
  FAIL("no error for " << file);
  return "";
}

// Per process, so that test runs of several build trees at once do not share files.
// A fresh folder inside the test case's own (harness.hpp).
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = chladni::test::test_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_plugin_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* kSpringScenario = R"(nodes:
  sheet: {type: lattice, nx: 3, ny: 3}
components:
  - type: fixture_ground_springs
    at: sheet
    k: 9
    m: 4
solver: {backend: fixture_dense, modes: 6}
)";

}  // namespace

TEST_CASE("a plugin's component and backend are registered with the plugin's file as origin",
          "[plugins]") {
  Registry r = plugin_builtins();
  PluginLoader loader;
  loader.load(plugin_fixture("good"), r);
  REQUIRE(r.find_component("fixture_ground_springs"));
  CHECK(r.find_component("fixture_ground_springs")->origin == plugin_fixture("good"));
  REQUIRE(r.find_backend("fixture_dense"));
  CHECK(r.find_backend("fixture_dense")->origin == plugin_fixture("good"));
  CHECK(r.find_component("membrane_patch")->origin == "built-in");
  REQUIRE(loader.loaded().size() == 1);
  CHECK(loader.loaded()[0].name == "fixture_good");
  CHECK(loader.loaded()[0].version == "1.2.3");
  CHECK(loader.loaded()[0].components == 1);
  CHECK(loader.loaded()[0].backends == 1);

  SECTION("loading the same file again is a no-op") {
    loader.load(plugin_fixture("good"), r);
    CHECK(loader.loaded().size() == 1);
  }
  SECTION("a tiny scenario runs with the plugin's component and backend: every λ = k/m") {
    const Scenario sc = load_scenario_text(kSpringScenario, "t.yaml", r, with_study_sections());
    const Model model = build_model(sc, r);
    const AssembledSystem sys = assemble(model);
    const ModalResult modal = solve_system(model, sys, sc, r);
    REQUIRE(modal.modes.size() == 6);
    for (const auto& m : modal.modes) CHECK(m.eigenvalue == Approx(9.0 / 4.0).epsilon(1e-12));
  }
}

TEST_CASE("every way a plugin can fail to load is a clear error naming the file", "[plugins]") {
  const fs::path dir = fresh_dir("failures");
  SECTION("a missing file") {
    const std::string f = (dir / "libmissing.so").string();
    CHECK(load_error(f) == "plugin '" + f + "' not found");
  }
  SECTION("a file that is not a shared library") {
    const std::string f = (dir / "libtext.so").string();
    write_plugin_text(f, "this is not a shared library\n");
    CHECK(load_error(f) == "plugin '" + f + "' is not a shared library");
  }
  SECTION("a directory") {
    CHECK(load_error(dir.string()) ==
          "plugin '" + dir.string() + "' is a directory, not a plugin file");
  }
  SECTION("an ELF file that the dynamic loader refuses") {
    const std::string f = (dir / "libtruncated.so").string();
    write_plugin_text(f, std::string("\x7f"
                                     "ELF",
                                     4));
    CHECK_THAT(load_error(f), Catch::StartsWith("plugin '" + f + "' cannot be loaded: "));
  }
  SECTION("a missing entry point") {
    CHECK(load_error(plugin_fixture("no_entry")) ==
          "plugin '" + plugin_fixture("no_entry") +
              "' has no entry point 'chladni_plugin_entry' (define it with CHLADNI_PLUGIN_ENTRY "
              "from chladni/plugin_api.hpp)");
  }
  SECTION("a plugin built for another API version is refused before anything else is called") {
    CHECK(load_error(plugin_fixture("wrong_api")) ==
          "plugin '" + plugin_fixture("wrong_api") +
              "' was built for chladni plugin API 0; this chladni supports API " +
              std::to_string(CHLADNI_PLUGIN_API_VERSION));
  }
  SECTION("a plugin that registers nothing") {
    CHECK(load_error(plugin_fixture("registers_nothing")) ==
          "plugin '" + plugin_fixture("registers_nothing") +
              "' registered no component, backend or output writer");
  }
  SECTION("a duplicate component name names both origins; the plugin's other entry is not added") {
    CHECK(load_error(plugin_fixture("duplicate")) ==
          "plugin '" + plugin_fixture("duplicate") +
              "' cannot be registered: duplicate component name 'membrane_patch' (from " +
              plugin_fixture("duplicate") + "; already registered by built-in)");
  }
  SECTION("a plugin that throws during registration") {
    CHECK(load_error(plugin_fixture("throws")) ==
          "plugin '" + plugin_fixture("throws") +
              "' failed while registering: the fixture's configuration file is missing");
  }
}

TEST_CASE("two plugins with the same component name: the second names both files", "[plugins]") {
  const fs::path dir = fresh_dir("copy");
  const std::string copy = (dir / "libcopy.so").string();
  fs::copy_file(plugin_fixture("good"), copy);
  Registry r = plugin_builtins();
  PluginLoader loader;
  loader.load(plugin_fixture("good"), r);
  CHECK_THROWS_WITH(loader.load(copy, r), "plugin '" + copy +
                                              "' cannot be registered: duplicate component name "
                                              "'fixture_ground_springs' (from " +
                                              copy + "; already registered by " +
                                              plugin_fixture("good") + ")");
}

TEST_CASE("CHLADNI_PLUGIN_PATH lists directories and files", "[plugins]") {
  const fs::path dir = fresh_dir("search_path");
  fs::copy_file(plugin_fixture("good"), dir / "libgood.so");
  write_plugin_text(dir / "README.txt", "not a plugin, and not *.so: ignored\n");
  CHECK(expand_plugin_path(dir.string() + "::" + plugin_fixture("throws")) ==
        std::vector<std::string>{(dir / "libgood.so").string(), plugin_fixture("throws")});
  CHECK_THROWS_WITH(expand_plugin_path("/nonexistent/plugins"),
                    "plugin '/nonexistent/plugins' not found");
  Registry r = plugin_builtins();
  PluginLoader loader;
  loader.load_search_path(dir.string(), r);
  CHECK(r.find_component("fixture_ground_springs"));
}

TEST_CASE("scenario plugins are loaded before the components are checked", "[plugins]") {
  const fs::path dir = fresh_dir("scenario");
  fs::create_directories(dir / "lib");
  fs::copy_file(plugin_fixture("good"), dir / "lib" / "libgood.so");
  const fs::path file = dir / "springs.yaml";
  write_plugin_text(file, std::string("plugins: [lib/libgood.so]\n") + kSpringScenario);
  Registry r = plugin_builtins();
  PluginLoader loader;
  const auto refs = scenario_plugins(file.string());
  REQUIRE(refs.size() == 1);
  CHECK(refs[0].path == (dir / "lib" / "libgood.so").string());  // relative to the scenario
  loader.load_references(refs, r);
  const Scenario sc = load_scenario(file.string(), r, with_study_sections());
  CHECK(sc.components[0].type == "fixture_ground_springs");
  REQUIRE(sc.plugins.size() == 1);
  CHECK(sc.plugins[0].written == "lib/libgood.so");
}

TEST_CASE("a scenario plugin's error names the entry's file:line:column", "[plugins]") {
  const fs::path dir = fresh_dir("scenario_errors");
  const fs::path file = dir / "bad.yaml";
  write_plugin_text(file, "plugins:\n  - libmissing.so\n  - " + plugin_fixture("wrong_api") + "\n" +
                              kSpringScenario);
  Registry r = plugin_builtins();
  PluginLoader loader;
  try {
    loader.load_references(scenario_plugins(file.string()), r);
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string f = file.string();
    CHECK(e.diagnostics().format() ==
          f + ":2:5: error: plugins[0]: plugin '" + (dir / "libmissing.so").string() +
              "' not found\n" + f + ":3:5: error: plugins[1]: plugin '" +
              plugin_fixture("wrong_api") +
              "' was built for chladni plugin API 0; this chladni supports API " +
              std::to_string(CHLADNI_PLUGIN_API_VERSION) + "\n");
  }
}

TEST_CASE("the plugins key must be a list of file names", "[plugins]") {
  Registry r = plugin_builtins();
  try {
    load_scenario_text("plugins: lib.so\ncomponents: []\n", "p.yaml", r, with_study_sections());
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.diagnostics().format(),
               Catch::Contains("p.yaml:1:10: error: plugins: expected a list of plugin files, "
                               "got 'lib.so'\n"));
  }
}

TEST_CASE("chladni list and run with plugins from the environment and the scenario",
          "[plugins][cli]") {
  const fs::path dir = fresh_dir("cli");
  fs::copy_file(plugin_fixture("good"), dir / "libgood.so");
  const std::string env = "CHLADNI_PLUGIN_PATH=" + dir.string();
  const CliRun list = run_chladni("list", env);
  CHECK(list.code == 0);
  CHECK_THAT(list.output(),
             Catch::Contains("fixture_ground_springs [" + (dir / "libgood.so").string() + "]"));
  CHECK_THAT(list.output(),
             Catch::Contains("fixture_dense [" + (dir / "libgood.so").string() + "]"));
  CHECK_THAT(list.output(), Catch::Contains("fixture_good 1.2.3"));

  const CliRun bad = run_chladni("list", "CHLADNI_PLUGIN_PATH=" + plugin_fixture("throws"));
  CHECK(bad.code == 2);
  CHECK(bad.output() == "chladni: plugin '" + plugin_fixture("throws") +
                            "' failed while registering: the fixture's configuration file is "
                            "missing (from CHLADNI_PLUGIN_PATH)\n");

  write_plugin_text(dir / "springs.yaml", std::string("plugins: [libgood.so]\n") + kSpringScenario);
  const CliRun ran = run_chladni("run " + (dir / "springs.yaml").string() +
                                 " --figures none --out " + (dir / "out").string());
  CHECK(ran.code == 0);
  CHECK_THAT(ran.output(), Catch::Contains("2.25"));
  CHECK(fs::exists(dir / "out" / "eigenvalues.csv"));
}

TEST_CASE("a plugin's output writer runs in the result directory, summary.json names origins",
          "[plugins]") {
  Registry r = plugin_builtins();
  PluginLoader loader;
  loader.load(plugin_fixture("good"), r);
  REQUIRE(r.find_writer("fixture_eigenvalue_list"));
  CHECK(r.find_writer("fixture_eigenvalue_list")->origin == plugin_fixture("good"));
  CHECK(loader.loaded()[0].writers == 1);
  const fs::path dir = fresh_dir("writer");
  const Scenario sc =
      load_scenario_text(std::string(kSpringScenario) +
                             "output:\n  figures: none\n  writers:\n    - fixture_eigenvalue_list\n"
                             "    - {type: fixture_eigenvalue_list, file: two.txt, count: 2}\n",
                         "t.yaml", r, with_study_sections());
  RunOptions opts;
  opts.out_dir = (dir / "out").string();
  std::ostringstream log;
  const RunOutcome out = run_scenario(sc, r, opts, log);
  REQUIRE(out.written);
  std::ifstream lowest(dir / "out" / "lowest.txt"), two(dir / "out" / "two.txt");
  int lines = 0;
  for (double v; lowest >> v; ++lines) CHECK(v == Approx(9.0 / 4.0).epsilon(1e-12));
  CHECK(lines == 3);
  lines = 0;
  for (double v; two >> v;) ++lines;
  CHECK(lines == 2);
  std::stringstream summary;
  summary << std::ifstream(dir / "out" / "summary.json").rdbuf();
  CHECK_THAT(summary.str(), Catch::Contains("\"component fixture_ground_springs\": \"" +
                                            plugin_fixture("good") + "\""));
  CHECK_THAT(summary.str(), Catch::Contains("\"files\": [\n        \"two.txt\""));

  SECTION("an unknown writer is an input error with a did-you-mean") {
    try {
      load_scenario_text(
          std::string(kSpringScenario) + "output: {writers: [fixture_eigenvalue_lst]}\n", "t.yaml",
          r, with_study_sections());
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK_THAT(e.diagnostics().format(),
                 Catch::Contains("output.writers[0]: unknown output writer "
                                 "'fixture_eigenvalue_lst'; did you mean "
                                 "'fixture_eigenvalue_list'?"));
    }
  }
}
