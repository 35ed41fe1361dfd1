#include "chladni/problem_size.hpp"

#include <algorithm>
#include <cmath>

namespace chladni {

double lattice_cholesky_nonzeros(double unknowns) {
  constexpr double kFill = 2.5;  // calibrated in problem_size.hpp
  const double n = std::max(unknowns, 2.0);
  return kFill * n * std::log2(n);
}

}  // namespace chladni
