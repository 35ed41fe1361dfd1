#include "backend_slepc/eps_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <vector>

#include "backend_slepc/petsc_failure.hpp"
#include "chladni/stopwatch.hpp"

namespace chladni {
namespace {

using Clock = SteadyClock;

// Frees PETSc objects of one scope, also when a PETSc call throws.
struct VecGuard {
  Vec v = nullptr;
  ~VecGuard() { VecDestroy(&v); }
};
struct ScatterGuard {
  VecScatter s = nullptr;
  ~ScatterGuard() { VecScatterDestroy(&s); }
};

}  // namespace

EpsSolver::EpsSolver(const DistributedPencil& pencil, std::pair<long long, long long> rows,
                     MPI_Comm comm)
    : pencil_(pencil), rows_(rows), comm_(comm) {
  petsc_check(EPSCreate(comm_, &eps_));
}

EpsSolver::~EpsSolver() { EPSDestroy(&eps_); }

void EpsSolver::configure(const SolverRequest& request, const EpsSettings& settings,
                          double target) {
  petsc_check(EPSSetOperators(eps_, pencil_.K(), pencil_.M()));
  petsc_check(EPSSetProblemType(eps_, EPS_GHEP));
  const auto ncv = settings.ncv > 0 ? static_cast<PetscInt>(settings.ncv) : PETSC_DEFAULT;
  petsc_check(EPSSetDimensions(eps_, request.modes, ncv, PETSC_DEFAULT));
  petsc_check(EPSSetTolerances(eps_, request.tolerance, request.max_iterations));
  // The target is the shift below the spectrum, so the modes nearest it are the lowest ones,
  // zero modes of a free sheet included, and K − σM stays positive definite.
  petsc_check(EPSSetTarget(eps_, target));
  if (settings.method == EpsMethod::ShiftInvert)
    configure_shift_invert();
  else
    configure_factorization_free();
  set_start_vector(request);
  petsc_check(EPSSetFromOptions(eps_));
}

void EpsSolver::configure_shift_invert() {
  petsc_check(EPSSetType(eps_, EPSKRYLOVSCHUR));
  petsc_check(EPSSetWhichEigenpairs(eps_, EPS_TARGET_MAGNITUDE));
  ST st = nullptr;
  KSP ksp = nullptr;
  PC pc = nullptr;
  petsc_check(EPSGetST(eps_, &st));
  petsc_check(STSetType(st, STSINVERT));
  petsc_check(STGetKSP(st, &ksp));
  petsc_check(KSPSetType(ksp, KSPPREONLY));
  petsc_check(KSPGetPC(ksp, &pc));
  petsc_check(PCSetType(pc, PCCHOLESKY));
  petsc_check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
}

void EpsSolver::configure_factorization_free() {
  // LOBPCG needs only products with K and M and a preconditioner for K − σM: nothing is
  // factored, so memory stays proportional to the unknowns. It is slower than MUMPS
  // shift-invert at every size measured (docs/performance.md); Krylov–Schur with an inner CG +
  // BoomerAMG solve is reachable with -st_ksp_type cg -st_pc_type hypre -st_ksp_rtol 1e-12.
  petsc_check(EPSSetType(eps_, EPSLOBPCG));
  petsc_check(EPSSetWhichEigenpairs(eps_, EPS_SMALLEST_REAL));
  ST st = nullptr;
  KSP ksp = nullptr;
  PC pc = nullptr;
  petsc_check(EPSGetST(eps_, &st));
  petsc_check(STSetType(st, STPRECOND));
  petsc_check(STGetKSP(st, &ksp));
  petsc_check(KSPSetType(ksp, KSPPREONLY));
  petsc_check(KSPGetPC(ksp, &pc));
  petsc_check(PCSetType(pc, PCHYPRE));
  petsc_check(PCHYPRESetType(pc, "boomeramg"));
}

// The framework's start vector (seeded, the same for every backend and process count), so
// the results do not depend on how many processes share the problem.
void EpsSolver::set_start_vector(const SolverRequest& request) {
  PetscInt n = 0;
  petsc_check(MatGetSize(pencil_.K(), &n, nullptr));
  const Eigen::VectorXd full = make_start_vector(static_cast<Eigen::Index>(n), request);
  VecGuard v;
  petsc_check(MatCreateVecs(pencil_.K(), &v.v, nullptr));
  PetscScalar* local = nullptr;
  petsc_check(VecGetArray(v.v, &local));
  std::copy(full.data() + rows_.first, full.data() + rows_.second, local);
  petsc_check(VecRestoreArray(v.v, &local));
  petsc_check(EPSSetInitialSpace(eps_, 1, &v.v));
}

SolverResult EpsSolver::solve(int modes) {
  SolverResult r;
  const auto setup_start = Clock::now();
  petsc_check(EPSSetUp(eps_));  // shift-invert: the factorization of K − σM happens here
  r.factorization_seconds = seconds_since(setup_start);
  const auto solve_start = Clock::now();
  petsc_check(EPSSolve(eps_));
  r.iteration_seconds = seconds_since(solve_start);
  PetscInt iterations = 0;
  petsc_check(EPSGetIterationNumber(eps_, &iterations));
  r.iterations = static_cast<int>(iterations);
  collect(modes, r);
  return r;
}

void EpsSolver::collect(int modes, SolverResult& r) const {
  PetscInt found = 0;
  petsc_check(EPSGetConverged(eps_, &found));
  std::vector<std::pair<double, int>> order(found);
  for (PetscInt i = 0; i < found; ++i) {
    PetscScalar lambda = 0;
    petsc_check(EPSGetEigenvalue(eps_, i, &lambda, nullptr));
    order[i] = {lambda, static_cast<int>(i)};
  }
  std::sort(order.begin(), order.end());  // ascending λ whatever order EPS found them in
  const int take = std::min<int>(modes, static_cast<int>(found));
  PetscInt n = 0;
  petsc_check(MatGetSize(pencil_.K(), &n, nullptr));
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  r.eigenvalues.resize(take);
  r.vectors.resize(rank == 0 ? n : 0, take);
  r.k_one_norm = pencil_.k_one_norm();
  r.m_one_norm = pencil_.m_one_norm();
  VecGuard x, x0;
  ScatterGuard gather;
  petsc_check(MatCreateVecs(pencil_.K(), &x.v, nullptr));
  petsc_check(VecScatterCreateToZero(x.v, &gather.s, &x0.v));
  for (int k = 0; k < take; ++k) {
    r.eigenvalues[k] = order[k].first;
    store_mode(order[k].second, k, x.v, x0.v, gather.s, r);
  }
  r.converged = take;
  r.write_outputs = rank == 0;
  PetscInt nev = 0, ncv = 0, mpd = 0;
  petsc_check(EPSGetDimensions(eps_, &nev, &ncv, &mpd));
  r.method = fmt::format("SLEPc {}, ncv {}", description(), ncv);
  if (take == modes) {
    r.status = SolveStatus::Converged;
    return;
  }
  EPSConvergedReason reason;
  petsc_check(EPSGetConvergedReason(eps_, &reason));
  r.status = SolveStatus::NotConverged;
  r.message = fmt::format(
      "SLEPc ({}) found {} of {} modes after {} iterations ({}); raise solver.max_iterations or "
      "solver.options.ncv, or loosen solver.tolerance",
      description(), take, modes, r.iterations, EPSConvergedReasons[reason]);
}

// Scales eigenpair `index` to xᵀMx = 1 (the framework's convention), records its residual and
// gathers it into column `column` on rank 0.
void EpsSolver::store_mode(int index, int column, Vec x, Vec x0, VecScatter gather,
                           SolverResult& r) const {
  petsc_check(EPSGetEigenvector(eps_, index, x, nullptr));
  VecGuard mx;
  petsc_check(VecDuplicate(x, &mx.v));
  petsc_check(MatMult(pencil_.M(), x, mx.v));
  PetscScalar xmx = 0;
  petsc_check(VecDot(x, mx.v, &xmx));
  petsc_check(VecScale(x, 1.0 / std::sqrt(xmx)));
  r.residuals.push_back(residual(x, r.eigenvalues[column], *r.k_one_norm));
  petsc_check(VecScatterBegin(gather, x, x0, INSERT_VALUES, SCATTER_FORWARD));
  petsc_check(VecScatterEnd(gather, x, x0, INSERT_VALUES, SCATTER_FORWARD));
  if (r.vectors.rows() == 0) return;
  const PetscScalar* values = nullptr;
  petsc_check(VecGetArrayRead(x0, &values));
  std::copy(values, values + r.vectors.rows(), r.vectors.col(column).data());
  petsc_check(VecRestoreArrayRead(x0, &values));
}

// The framework's definition, ‖Kx − λMx‖₂ / (‖K‖₁ ‖x‖₂), computed on the distributed vectors.
double EpsSolver::residual(Vec x, double lambda, double k_norm) const {
  VecGuard kx, mx;
  petsc_check(VecDuplicate(x, &kx.v));
  petsc_check(VecDuplicate(x, &mx.v));
  petsc_check(MatMult(pencil_.K(), x, kx.v));
  petsc_check(MatMult(pencil_.M(), x, mx.v));
  petsc_check(VecAXPY(kx.v, -lambda, mx.v));
  PetscReal r_norm = 0, x_norm = 0;
  petsc_check(VecNorm(kx.v, NORM_2, &r_norm));
  petsc_check(VecNorm(x, NORM_2, &x_norm));
  const double denom = k_norm * x_norm;
  return denom > 0 ? r_norm / denom : r_norm;
}

std::string EpsSolver::description() const {
  EPSType eps_type = nullptr;
  STType st_type = nullptr;
  KSPType ksp_type = nullptr;
  PCType pc_type = nullptr;
  ST st = nullptr;
  KSP ksp = nullptr;
  PC pc = nullptr;
  EPSGetType(eps_, &eps_type);
  EPSGetST(eps_, &st);
  STGetType(st, &st_type);
  STGetKSP(st, &ksp);
  KSPGetType(ksp, &ksp_type);
  KSPGetPC(ksp, &pc);
  PCGetType(pc, &pc_type);
  MatSolverType solver = nullptr;
  PetscBool factored = PETSC_FALSE;
  PetscObjectTypeCompareAny(reinterpret_cast<PetscObject>(pc), &factored, PCCHOLESKY, PCLU, "");
  if (factored) PCFactorGetMatSolverType(pc, &solver);
  return fmt::format("{}, {}, {} + {}{}", eps_type ? eps_type : "?", st_type ? st_type : "?",
                     ksp_type ? ksp_type : "?", pc_type ? pc_type : "?",
                     solver ? fmt::format(" ({})", solver) : "");
}

}  // namespace chladni
