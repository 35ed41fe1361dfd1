#pragma once
// PETSc (and with it MPI) for the whole process: initialised on first use, finalised at exit.
// Only the slepc plugin knows about it; the framework never names PETSc or MPI.
#include <petscsys.h>

#include <string>
#include <utility>

namespace chladni {

class PetscSession {
 public:
  /// Initialises PETSc on the first call (MPI too, unless already initialised) and registers
  /// PETSc's finalisation to run at exit. Throws PetscFailure when PETSc cannot start.
  static PetscSession& get();

  MPI_Comm comm() const { return PETSC_COMM_WORLD; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Rows [first, last) of an n-row matrix this process owns: contiguous blocks, the first
  /// n mod size processes one row larger (PETSc's own split).
  std::pair<long long, long long> rows(long long n) const;

  /// The message of the last error PETSc raised on this process, then forgets it.
  static std::string take_error();

 private:
  PetscSession();
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace chladni
