#pragma once
// A scenario as loaded and validated from YAML: everything needed to build and solve a model.
#include <optional>
#include <string>
#include <vector>

#include "chladni/drive_spec.hpp"
#include "chladni/node_selection.hpp"
#include "chladni/output_writer.hpp"
#include "chladni/parameter.hpp"
#include "chladni/solver_backend.hpp"
#include "chladni/sweep_spec.hpp"

namespace chladni {

/// A named scenario parameter (`parameters: {Fs: 1}`), possibly overridden by `--set`.
struct NamedParameter {
  std::string name;
  double value = 0;
  std::string written;  ///< as written in the file (a number or a $-expression)
  bool overridden = false;
  SourceMark mark;
};

/// A structured lattice node source (`nodes: {sheet: {type: lattice, nx: 150, ny: 150}}`).
struct LatticeSpec {
  std::string name;
  long long nx = 0, ny = 0;
  double spacing = 1, x0 = 0, y0 = 0;
  SourceMark mark;
  std::string key_path;
};

/// One entry of `components:`, with parameters validated against the component's schema.
struct ComponentSpec {
  std::string type;
  std::string name;
  ParamSet params;
  SourceMark mark;
  std::string key_path;
};

struct SolverSpec {
  std::string backend = "eigen";
  SolverRequest request;
  double cluster_tolerance = 1e-8;  ///< relative gap below which eigenvalues form one cluster
  /// A zero (rigid-body) mode is within rounding of 0 and below this times the first nonzero
  /// eigenvalue, and the inertia of K − τM confirms it (completeness.hpp).
  double zero_tolerance = 1e-6;
  /// "inertia": prove by Sylvester's law that no mode below the last reported one was missed
  /// (completeness.hpp); "auto": the same up to kAutoInertiaUnknowns; "none": skip the proof (the
  /// result is marked not verified).
  std::string verify = "auto";
  /// "canonical": rotate each cluster of repeated eigenvalues to the solver-independent basis of
  /// canonical_basis.hpp; "solver": keep the basis the backend returned.
  std::string basis = "canonical";
};

struct OutputSpec {
  std::string figures = "chladni";  ///< none | chladni | all
  int figure_size = 640;
  bool vtk = true;
  bool mode_csv = true;
  std::vector<WriterSpec> writers;  ///< `writers:`, registered output writers to run as well
};

/// One entry of the top-level `plugins:` list: a plugin file to load before the components are
/// checked.
struct PluginReference {
  std::string path;      ///< resolved against the scenario file's folder
  std::string written;   ///< as written in the scenario
  SourceMark mark;       ///< where it was written, for errors
  std::string key_path;  ///< "plugins[0]"
};

struct Scenario {
  std::string file;          ///< path as given
  std::string name;          ///< `name:` or the file's stem
  std::string description;
  std::string content_hash;  ///< FNV-1a 64 of the file's bytes, hex
  std::vector<PluginReference> plugins;  ///< `plugins:`, loaded before the rest was read
  std::vector<NamedParameter> parameters;
  std::vector<LatticeSpec> lattices;
  std::vector<ComponentSpec> components;
  std::vector<NodeSelection> fixed;
  SolverSpec solver;
  OutputSpec output;
  std::optional<DriveSpec> drive;  ///< `drive:`, used by `chladni drive`
  std::optional<SweepSpec> sweep;  ///< `sweep:`, used by `chladni sweep`
};

}  // namespace chladni
