#include "chladni/resource_guard.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "chladni/diagnostics.hpp"

namespace chladni {
namespace {

// Peak RSS of `chladni check` on fixed sheets: 261 MB at 600², 643 MB at 1000², i.e. about 650
// bytes per node for the node model and its sets, the triplets of K and M and the compressed
// matrices (the process's own ~20 MB included).
constexpr double kAssemblyBytesPerNode = 650;
// A 5-point lattice node has 5 entries in K; chains and rings have 3 and 5.
constexpr double kNonzerosPerNode = 5;

std::string bytes_text(double b) {
  if (b >= 1e12) return fmt::format("{:.3g} TB", b / 1e12);
  if (b >= 1e9) return fmt::format("{:.1f} GB", b / 1e9);
  return fmt::format("{:.0f} MB", b / 1e6);
}

std::optional<double> parse_bytes(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !(v > 0)) return std::nullopt;
  const std::string unit(end);
  const double scale = unit.empty() || unit == "B" ? 1
                       : unit == "K"               ? 1e3
                       : unit == "M"               ? 1e6
                       : unit == "G"               ? 1e9
                       : unit == "T"               ? 1e12
                                                   : 0;
  if (scale == 0) return std::nullopt;
  return v * scale;
}

std::optional<double> meminfo_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) return static_cast<double>(pages) * static_cast<double>(page);
  return std::nullopt;
}

// A container's limit is lower than the host's free memory; cgroup v2 states it here.
std::optional<double> cgroup_limit() {
  std::ifstream max("/sys/fs/cgroup/memory.max"), current("/sys/fs/cgroup/memory.current");
  std::string limit;
  double used = 0;
  if (!(max >> limit) || limit == "max" || !(current >> used)) return std::nullopt;
  const auto l = parse_bytes(limit);
  if (!l) return std::nullopt;
  return std::max(*l - used, 0.0);
}

// The node source that contributes most nodes: where the message points.
const NodeSourceSpec* largest_source(const ModelSpec& spec, const Registry& registry) {
  const NodeSourceSpec* best = nullptr;
  double most = -1;
  for (const auto& source : spec.node_sources)
    if (const double n = registry.node_source(source.type).count(source.params); n > most)
      best = &source, most = n;
  return best;
}

}  // namespace

ProblemSize scenario_size(const ModelSpec& spec, const Registry& registry) {
  ProblemSize s;
  for (const auto& source : spec.node_sources)
    s.nodes += registry.node_source(source.type).count(source.params);
  s.unknowns = s.nodes;
  s.nonzeros = kNonzerosPerNode * s.nodes;
  return s;
}

ProblemSize model_size(const Model& model) {
  ProblemSize s;
  s.nodes = static_cast<double>(model.nodes.size());
  s.unknowns = std::max(s.nodes - static_cast<double>(model.fixed.size()), 0.0);
  s.nonzeros = kNonzerosPerNode * s.unknowns;
  return s;
}

double assembly_bytes(const ProblemSize& size) { return kAssemblyBytesPerNode * size.nodes; }

std::optional<double> available_memory_bytes() {
  if (const char* env = std::getenv("CHLADNI_MEMORY_AVAILABLE"))
    if (auto v = parse_bytes(env)) return v;
  auto avail = meminfo_available();
  if (const auto cg = cgroup_limit()) avail = avail ? std::min(*avail, *cg) : *cg;
  return avail;
}

std::size_t node_limit() {
  constexpr std::size_t kUnknownMemoryLimit = 1'000'000'000;
  const auto avail = available_memory_bytes();
  if (!avail) return kUnknownMemoryLimit;
  return static_cast<std::size_t>(std::max(*avail / kAssemblyBytesPerNode, 1.0));
}

void check_resources(const ProblemSize& size, const BackendInUse& solver, const ModelSpec& spec,
                     const Registry& registry, std::optional<double> available) {
  if (!available) return;
  const double assembly = assembly_bytes(size);
  const auto solve = solver.backend.estimate_memory(size, solver.request);
  const double need = assembly + (solve ? solve->bytes : 0);
  if (need <= *available) return;
  const NodeSourceSpec* where = largest_source(spec, registry);
  const std::string solve_text =
      solve ? fmt::format(" and the '{}' backend about {} ({})", solver.name,
                          bytes_text(solve->bytes), solve->what)
            : "";
  const std::string advice =
      solve && !solve->advice.empty() ? solve->advice : "use a coarser lattice";
  throw InputError(
      where ? where->mark : SourceMark{spec.file, 0, 0}, where ? where->key_path : "",
      fmt::format("the problem is too large for this machine: about {:.3g} unknowns and {:.3g} "
                  "nonzeros in K; assembly needs about {}{}, {} in all, but {} is available. "
                  "To go on, {}",
                  size.unknowns, size.nonzeros, bytes_text(assembly), solve_text, bytes_text(need),
                  bytes_text(*available), advice));
}

void check_backend_limits(const ProblemSize& built, const BackendInUse& solver,
                          const ModelSpec& spec, const Registry& registry) {
  const auto refused =
      solver.backend.refusal(static_cast<long long>(built.unknowns), solver.request);
  if (!refused) return;
  const NodeSourceSpec* where = largest_source(spec, registry);
  throw InputError(where ? where->mark : SourceMark{spec.file, 0, 0}, where ? where->key_path : "",
                   *refused);
}

}  // namespace chladni
