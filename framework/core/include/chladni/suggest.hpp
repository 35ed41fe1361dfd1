#pragma once
// "Did you mean" suggestions for mistyped names (keys, components, backends).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chladni {

/// Edit distance (insert, delete, substitute, adjacent swap), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The closest candidate, if it is close enough to be a plausible typo.
std::optional<std::string> did_you_mean(std::string_view word,
                                        const std::vector<std::string>& candidates);

/// "unknown X 'word'; did you mean 'y'? (valid: a, b, c)"
std::string unknown_name_message(std::string_view what, std::string_view word,
                                 const std::vector<std::string>& candidates);

}  // namespace chladni
