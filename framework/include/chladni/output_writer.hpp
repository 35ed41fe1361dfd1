#pragma once
/// \file output_writer.hpp
/// Output writers: extra result files of a run, from a plugin (or the built-ins), chosen by name
/// under the scenario's `output.writers`. A writer sees everything the run produced (RunData in
/// run_pipeline.hpp: the scenario, the nodes, K and M, the modes) and writes into the result
/// directory while it is staged, so its files appear with the rest or not at all.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "chladni/parameter.hpp"

namespace chladni {

struct RunData;

class OutputWriter {
 public:
  virtual ~OutputWriter() = default;
  /// Writes into `dir` and returns the files written, relative to it (they are listed in
  /// summary.json). Throw std::runtime_error naming the file on failure: the run then reports
  /// the error and writes nothing.
  virtual std::vector<std::string> write(const RunData& run, const std::string& dir) const = 0;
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
