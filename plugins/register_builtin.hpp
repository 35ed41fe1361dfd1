#pragma once
// The built-in plugins: what the chladni program, the tests and the benchmarks start with.
#include "chladni/registry.hpp"

namespace chladni {

/// Adds every built-in component and backend (the one list is register_builtin.cpp).
void register_builtin(Registry& registry);

}  // namespace chladni
