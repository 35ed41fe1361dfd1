#pragma once
// What a finished sweep writes beside its point directories: sweep.csv (one row per point and
// mode, with track ids), sweep.json (the plan and how it ran), and the sweep's figures and
// index.html (sweep_figures.cpp).
#include <string>

#include "chladni/sweep_plan.hpp"
#include "chladni/sweep_runner.hpp"
#include "chladni/sweep_tracks.hpp"

namespace chladni {

/// The columns of sweep.csv: `point`, one per swept parameter, then these (a contract with
/// users' scripts), then the extras.
inline constexpr const char* kSweepModeColumns =
    "mode,eigenvalue,frequency_hz,cluster,multiplicity,track,mac";
inline constexpr const char* kSweepExtraColumns = "match,parent_point,parent_mode";

/// Writes `dir/sweep.csv` atomically (a temporary file renamed into place).
void write_sweep_csv(const SweepPlan& plan, const SweepTracks& tracks, const std::string& dir);

/// Writes `dir/sweep.json` atomically; `complete` is false while points are missing.
void write_sweep_json(const SweepPlan& plan, const SweepRunOutcome& run, const SweepTracks* tracks,
                      bool complete, const std::string& dir);

/// Frequency against each swept parameter (one curve per track), the MAC matrix of every
/// tracking step, and index.html linking each point's gallery. Returns the number of images.
int write_sweep_figures(const SweepPlan& plan, const SweepTracks& tracks, const std::string& dir,
                        int figure_size);

/// Writes `path` by way of a temporary file in the same directory and a rename, so a reader
/// never sees half of it. Throws std::runtime_error naming the path.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace chladni
