#include "backend_slepc/petsc_session.hpp"

#include <slepcsys.h>

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "backend_slepc/petsc_failure.hpp"

namespace chladni {
namespace {

std::string& last_error() {
  static std::string message;
  return message;
}

// PETSc's default handler prints a traceback on every rank; chladni reports errors itself, as
// a failed solve (one process) or one message before MPI_Abort (several), so keep the first
// message of the chain and stay silent.
PetscErrorCode keep_message(MPI_Comm, int line, const char* function, const char* file,
                            PetscErrorCode code, PetscErrorType type, const char* message, void*) {
  if (type == PETSC_ERROR_INITIAL) {
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    last_error() = std::string(message && *message ? message : (text ? text : "PETSc error")) +
                   " (in " + function + ", " + file + ":" + std::to_string(line) + ")";
  }
  return code;
}

void finalize() {
  PetscBool finalized = PETSC_FALSE;
  PetscFinalized(&finalized);
  if (!finalized) SlepcFinalize();
}

}  // namespace

void petsc_check(PetscErrorCode code) {
  if (code == 0) return;
  std::string message = PetscSession::take_error();
  if (message.empty()) message = "PETSc error " + std::to_string(code);
  throw PetscFailure(message);
}

std::string PetscSession::take_error() { return std::exchange(last_error(), std::string()); }

PetscSession& PetscSession::get() {
  static PetscSession session;
  return session;
}

PetscSession::PetscSession() {
  // chladni handles signals and reports its own errors; options come from the scenario and the
  // command line (see ScopedOptions), not from argv here.
  static char program[] = "chladni";
  static char no_signals[] = "-no_signal_handler";
  static char* args[] = {program, no_signals, nullptr};
  int argc = 2;
  char** argv = args;
  if (SlepcInitialize(&argc, &argv, nullptr, nullptr) != 0)
    throw PetscFailure("PETSc/SLEPc could not be initialised (is MPI usable here?)");
  std::atexit(finalize);
  PetscPushErrorHandler(keep_message, nullptr);
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank_);
  MPI_Comm_size(PETSC_COMM_WORLD, &size_);
}

std::pair<long long, long long> PetscSession::rows(long long n) const {
  const long long base = n / size_, extra = n % size_;
  const long long first = rank_ * base + std::min<long long>(rank_, extra);
  return {first, first + base + (rank_ < extra ? 1 : 0)};
}

}  // namespace chladni
