#pragma once
// Where the chladni program finds its run-time modules (docs/architecture.md): backends and the
// MPI process group of sweeps, whose libraries would otherwise be loaded into every run.
#include <string>
#include <string_view>

namespace chladni::cli {

/// CHLADNI_MODULE_PATH when it is set (colon-separated directories and files, as
/// CHLADNI_PLUGIN_PATH; empty: no modules), otherwise the modules folder at the same place
/// relative to the executable in the build tree and in an installed prefix
/// (<prefix>/bin/chladni → <prefix>/lib/chladni/modules), or "" when that folder does not exist.
std::string module_path();

/// The module file called `file_name` in module_path(): the first directory holding it, or an
/// item that names it; empty when there is none.
std::string find_module(std::string_view file_name);

}  // namespace chladni::cli
