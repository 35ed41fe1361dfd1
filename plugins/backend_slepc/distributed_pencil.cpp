#include "backend_slepc/distributed_pencil.hpp"

#include <vector>

#include "backend_slepc/petsc_failure.hpp"

namespace chladni {
namespace {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
static_assert(sizeof(PetscInt) == sizeof(int), "PETSc with 64-bit indices needs an index copy");

// PETSc copies the local CSR block (rows [first, last), global column indices); the matrix
// is symmetric, marked so, since MUMPS's Cholesky and SLEPc's GHEP solvers rely on it.
Mat to_petsc(const SparseMatrix& A, std::pair<long long, long long> rows, MPI_Comm comm) {
  const RowMatrix R = A.middleRows(rows.first, rows.second - rows.first);
  const auto local = static_cast<PetscInt>(R.rows());
  const PetscInt* outer = R.outerIndexPtr();
  std::vector<PetscInt> starts(outer, outer + local + 1);
  for (auto& s : starts) s -= outer[0];
  Mat mat = nullptr;
  const auto n = static_cast<PetscInt>(A.rows());
  petsc_check(MatCreateMPIAIJWithArrays(comm, local, local, n, n, starts.data(),
                                        R.innerIndexPtr() + outer[0], R.valuePtr() + outer[0],
                                        &mat));
  petsc_check(MatSetOption(mat, MAT_SYMMETRIC, PETSC_TRUE));
  petsc_check(MatSetOption(mat, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
  return mat;
}

double one_norm(Mat A) {
  PetscReal norm = 0;
  petsc_check(MatNorm(A, NORM_1, &norm));
  return norm;
}

}  // namespace

DistributedPencil::DistributedPencil(const GeneralizedProblem& problem,
                                     std::pair<long long, long long> rows, MPI_Comm comm)
    : K_(to_petsc(problem.K, rows, comm)), M_(to_petsc(problem.M, rows, comm)) {}

DistributedPencil::~DistributedPencil() {
  MatDestroy(&K_);
  MatDestroy(&M_);
}

double DistributedPencil::k_one_norm() const { return one_norm(K_); }
double DistributedPencil::m_one_norm() const { return one_norm(M_); }

}  // namespace chladni
