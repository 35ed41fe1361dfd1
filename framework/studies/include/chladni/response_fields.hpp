#pragma once
// Real fields of a complex harmonic response x (the motion is Re(x e^{iωt})).
#include <Eigen/Dense>

#include "chladni/generalized_problem.hpp"

namespace chladni {

/// |x| per unknown: the amplitude each point vibrates with; sand gathers where it is smallest.
Eigen::VectorXd response_amplitude(const Eigen::VectorXcd& x);

/// The standing-wave part of the motion: Re(e^{−iθ} x) for the phase θ that maximises its
/// M-norm (the snapshot of largest deflection), with the framework's sign rule (largest entry
/// positive). At a resonance it is the resonant shape; its zero contour is the figure's nodal line.
Eigen::VectorXd response_shape(const Eigen::VectorXcd& x, const SparseMatrix& M);

/// The shape as weights: response_shape(x, M) = w[0]·Re x + w[1]·Im x (sign included), so that a
/// value outside the unknowns (a moving support) can be given the same snapshot.
Eigen::Vector2d response_shape_weights(const Eigen::VectorXcd& x, const SparseMatrix& M);

}  // namespace chladni
