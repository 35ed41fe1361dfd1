#include "backend_slepc/mumps_inertia.hpp"

#include <petscmat.h>

#include <chrono>

#include "backend_slepc/petsc_failure.hpp"

namespace chladni {
namespace {

/// Destroys a PETSc matrix or index set when the count leaves, also by an exception.
template <class T, PetscErrorCode (*Destroy)(T*)>
struct Owned {
  T value = nullptr;
  ~Owned() {
    if (value) Destroy(&value);
  }
};

}  // namespace

InertiaCount mumps_inertia(const DistributedPencil& pencil, double sigma, MPI_Comm comm) {
  const auto start = std::chrono::steady_clock::now();
  Owned<Mat, MatDestroy> shifted, factor;
  Owned<IS, ISDestroy> rows, cols;
  petsc_check(MatDuplicate(pencil.K(), MAT_COPY_VALUES, &shifted.value));
  petsc_check(MatAXPY(shifted.value, -sigma, pencil.M(), SUBSET_NONZERO_PATTERN));
  petsc_check(MatGetFactor(shifted.value, MATSOLVERMUMPS, MAT_FACTOR_CHOLESKY, &factor.value));
  // Inertia over several processes needs the root front factored without ScaLAPACK (ICNTL 13),
  // and null-pivot detection (ICNTL 24) says when σ is an eigenvalue.
  petsc_check(MatMumpsSetIcntl(factor.value, 13, 1));
  petsc_check(MatMumpsSetIcntl(factor.value, 24, 1));
  petsc_check(MatGetOrdering(shifted.value, MATORDERINGNATURAL, &rows.value, &cols.value));
  MatFactorInfo info;
  petsc_check(MatFactorInfoInitialize(&info));
  petsc_check(MatCholeskyFactorSymbolic(factor.value, shifted.value, rows.value, &info));
  petsc_check(MatCholeskyFactorNumeric(factor.value, shifted.value, &info));
  PetscInt negative = 0, zero = 0, positive = 0;
  petsc_check(MatGetInertia(factor.value, &negative, &zero, &positive));
  InertiaCount out;
  out.below = negative;
  out.singular = zero > 0;
  int processes = 1;
  MPI_Comm_size(comm, &processes);
  out.method =
      processes > 1 ? "MUMPS LDLᵀ over " + std::to_string(processes) + " processes" : "MUMPS LDLᵀ";
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace chladni
