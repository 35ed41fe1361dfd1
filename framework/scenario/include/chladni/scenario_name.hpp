#pragma once
// A scenario's `name:` is a label (titles, summary.json). The default result folder is derived
// from it, never taken as a path: only --out chooses an arbitrary path.
#include <optional>
#include <string>
#include <string_view>

namespace chladni {

/// Longest name accepted, in characters (a label, and a folder name well within NAME_MAX).
constexpr std::size_t kMaxNameLength = 100;

/// What is wrong with `name` as a label (empty, a control character, too long, nothing left to
/// name a folder), or nullopt.
std::optional<std::string> name_problem(std::string_view name);

/// One safe path component from a label: path separators, shell-unfriendly characters and
/// control characters become '_', `..` and leading dots are removed; at most 200 bytes.
/// Empty when nothing usable is left.
std::string folder_for_name(std::string_view name);

}  // namespace chladni
