#pragma once
// Arithmetic over named values: a scenario's "$Fc / 0.05", "$0.25/(n^2 - 4*n)", and a plate's
// thickness in x and y. In core (not scenario) so that a component can evaluate it per point.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chladni {

/// Looks a parameter up by name; nullopt when it is not defined.
using ParameterLookup = std::function<std::optional<double>(std::string_view)>;

/// Evaluates + - * / ^, unary minus, parentheses, numbers, parameter names and the functions
/// sqrt, sin, cos, exp, log, abs, floor, ceil and the constant pi. Throws std::invalid_argument
/// with a message that names the offending token.
double evaluate_expression(std::string_view text, const ParameterLookup& lookup);

/// Names referenced by an expression (for dependency checks and sweeps).
std::vector<std::string> expression_names(std::string_view text);

}  // namespace chladni
