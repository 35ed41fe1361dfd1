#pragma once
// A PETSc or SLEPc call that returned an error, carrying PETSc's own message.
#include <petscsys.h>

#include <stdexcept>
#include <string>

namespace chladni {

class PetscFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws PetscFailure with the message PETSc reported when `code` is an error.
void petsc_check(PetscErrorCode code);

}  // namespace chladni
