#include "backend_slepc/slepc_backend.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "backend_slepc/distributed_pencil.hpp"
#include "backend_slepc/eps_solver.hpp"
#include "backend_slepc/mumps_inertia.hpp"
#include "backend_slepc/petsc_failure.hpp"
#include "backend_slepc/petsc_session.hpp"
#include "backend_slepc/scoped_options.hpp"

namespace chladni {
namespace {

constexpr const char* kShiftInvert = "shift-invert";
constexpr const char* kFactorizationFree = "factorization-free";

EpsSettings read_settings(const ParamSet& o) {
  EpsSettings s;
  if (o.has("method") && o.string("method") == kFactorizationFree)
    s.method = EpsMethod::FactorizationFree;
  s.ncv = o.has("ncv") ? o.integer("ncv") : 0;
  return s;
}

// automatic_shift() over the distributed problem: each process holds only its rows of K and M,
// so the mean of K_ii / M_ii is summed across processes.
double shift_below_spectrum(const GeneralizedProblem& p, std::pair<long long, long long> rows,
                            const PetscSession& session) {
  double local = 0;
  for (long long i = rows.first; i < rows.second; ++i)
    local += p.K.coeff(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) /
             p.M.coeff(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
  double total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, session.comm());
  const double mean = total / static_cast<double>(std::max<Eigen::Index>(p.unknowns(), 1));
  return -1e-7 * (mean > 0 ? mean : 1.0);
}

// PETSc's and SLEPc's own words ("Zero pivot in LU factorization", an error number) mean
// nothing to a user without chladni's account of what failed and what to try.
std::string petsc_failure(std::string_view what) {
  return fmt::format(
      "the slepc backend's solve stopped with an error from PETSc, SLEPc or MUMPS; this "
      "happens when K − σM is singular (σ on an eigenvalue: set solver.shift), when memory "
      "runs out (use more processes), or when an option passed to PETSc is not accepted "
      "(check solver.options). PETSc said: {}",
      what);
}

// With several processes a failure may leave the others waiting in a collective call, so the
// failing process reports and takes the whole job down rather than returning.
[[noreturn]] void abort_all(const PetscSession& s, const std::string& message) {
  std::fprintf(stderr, "chladni: process %d of %d: %s\n", s.rank(), s.size(), message.c_str());
  std::fflush(stderr);
  MPI_Abort(s.comm(), 1);
  std::abort();
}

class SlepcBackend : public SolverBackend {
 public:
  std::optional<std::pair<long long, long long>> owned_rows(long long unknowns) override {
    const PetscSession& session = PetscSession::get();
    if (session.size() == 1) return std::nullopt;
    return session.rows(unknowns);
  }

  SolverResult solve(const GeneralizedProblem& problem, const SolverRequest& request) override {
    if (problem.unknowns() == 0)
      return SolverResult::failure("the problem has no unknowns (every node is fixed)");
    const PetscSession* session = nullptr;
    try {
      session = &PetscSession::get();
      return solve_here(problem, request, *session);
    } catch (const std::exception& e) {
      if (session && session->size() > 1) abort_all(*session, petsc_failure(e.what()));
      return SolverResult::failure(petsc_failure(e.what()));
    }
  }

  std::optional<InertiaCount> count_below(const GeneralizedProblem& problem,
                                          const SolverRequest& request, double sigma) override {
    (void)request;
    const PetscSession& session = PetscSession::get();
    try {
      const DistributedPencil pencil(problem, session.rows(problem.unknowns()), session.comm());
      return mumps_inertia(pencil, sigma, session.comm());
    } catch (const std::exception& e) {
      if (session.size() > 1) abort_all(session, e.what());
      InertiaCount failed_count;
      failed_count.singular = true;
      failed_count.method = fmt::format("MUMPS inertia failed: {}", e.what());
      return failed_count;
    }
  }

 private:
  static SolverResult solve_here(const GeneralizedProblem& problem, const SolverRequest& request,
                                 const PetscSession& session) {
    const auto rows = session.rows(problem.unknowns());
    const ScopedOptions options(request.options.extras(), request.backend_arguments);
    const DistributedPencil pencil(problem, rows, session.comm());
    const double sigma =
        request.shift ? *request.shift : shift_below_spectrum(problem, rows, session);
    EpsSolver eps(pencil, rows, session.comm());
    eps.configure(request, read_settings(request.options), sigma);
    SolverResult r = eps.solve(request.modes);
    r.shift = sigma;
    return r;
  }
};

}  // namespace

BackendEntry slepc_backend_entry() {
  BackendEntry e;
  e.name = "slepc";
  e.description =
      "SLEPc eigensolvers on PETSc matrices, distributed under mpirun: Krylov–Schur with "
      "shift-and-invert on a MUMPS Cholesky factorization, or factorization-free LOBPCG";
  e.schema
      .choice("method", {kShiftInvert, kFactorizationFree},
              "shift-invert: Krylov–Schur on a MUMPS Cholesky of K − σM; factorization-free: "
              "LOBPCG with BoomerAMG, for problems too large to factor")
      .otherwise(std::string(kShiftInvert));
  e.schema.integer("ncv", "Krylov basis size; 0 = SLEPc's default").non_negative().otherwise(0LL);
  // Any other key is a PETSc/SLEPc option without its dash, e.g. eps_tol: 1e-12 or
  // st_pc_factor_mat_solver_type: mumps; -eps_… options on the command line override them.
  e.schema.allow_extra_keys();
  e.factory = [] { return std::make_unique<SlepcBackend>(); };
  e.thread_safe = false;  // PETSc's options database and error handler are process-wide
  e.distributed = true;
  return e;
}

}  // namespace chladni
