#pragma once
/// \file output_writer.hpp
/// Output writers: extra result files of a run, from a plugin (or the built-ins), chosen by name
/// under the scenario's `output.writers`. A writer sees what the run produced (WriterRun: the
/// scenario's name, the nodes, K and M, the modes) and writes into the result directory while it
/// is staged, so its files appear with the rest or not at all.
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "chladni/generalized_problem.hpp"
#include "chladni/mode_info.hpp"
#include "chladni/node_model.hpp"
#include "chladni/parameter.hpp"

namespace chladni {

/// What a finished run gives an output writer.
struct WriterRun {
  const std::string& scenario_name;
  const std::string& scenario_file;  ///< as given on the command line
  const NodeModel& nodes;
  const GeneralizedProblem& problem;   ///< K, M and the unknown of each node
  const std::vector<ModeInfo>& modes;  ///< ascending
  const Eigen::MatrixXd& vectors;      ///< unknowns × modes, M-orthonormal
};

class OutputWriter {
 public:
  virtual ~OutputWriter() = default;
  /// Writes into `dir` and returns the files written, relative to it (they are listed in
  /// summary.json). Throw std::runtime_error naming the file on failure: the run then reports
  /// the error and writes nothing.
  virtual std::vector<std::string> write(const WriterRun& run, const std::string& dir) const = 0;
};

/// Creates a writer from its validated parameters (the entry of `output.writers`).
using WriterFactory = std::function<std::unique_ptr<OutputWriter>(const ParamSet&)>;

struct WriterEntry {
  std::string name;         ///< what `output.writers` names
  std::string description;  ///< one line for `chladni list`
  ParamSchema schema;       ///< its parameters, checked by the loader
  WriterFactory factory;
  std::string origin = "built-in";  ///< "built-in" or the plugin file it came from
};

/// One entry of `output.writers`, validated against the writer's schema.
struct WriterSpec {
  std::string type;
  ParamSet params;
  SourceMark mark;
  std::string key_path;
};

}  // namespace chladni
