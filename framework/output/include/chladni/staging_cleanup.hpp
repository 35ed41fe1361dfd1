#pragma once
// Staging directories (`.NAME.tmp-PID`) must not outlive their process. An interrupt (SIGINT,
// SIGTERM, SIGHUP) removes those in progress; a crash or SIGKILL leaves a marker behind, by which
// any later run removes them, whatever its --out.
#include <filesystem>
#include <functional>

namespace chladni {

/// Installs the handlers and the thread that removes the staging directories on an interrupt.
/// Call once, early in main. Without it an interrupt kills the process as before and the
/// directories wait for a later run.
void install_interrupt_cleanup();

/// A staging directory now in progress (absolute or relative to the working directory), and
/// its marker in the user's cache (XDG_CACHE_HOME or ~/.cache, chladni/staging/).
void register_staging(const std::filesystem::path& staging);
/// Runs `rename` (the commit) while no interrupt can remove anything, then forgets `staging`.
void commit_staging(const std::filesystem::path& staging, const std::function<void()>& rename);
/// Forgets `staging` (removed by its owner).
void forget_staging(const std::filesystem::path& staging);

/// Removes the staging directories whose markers name a process that no longer runs.
void remove_abandoned_staging_everywhere();

/// The process of a staging directory's name `.NAME.tmp-PID` or `.NAME.tmp-PID.old`, or 0.
long staging_pid(const std::string& filename);

}  // namespace chladni
