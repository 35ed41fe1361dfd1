#pragma once
// The interface of the MPI process-group module libchladni_mpi.so (this folder): what
// `mpirun -np N chladni sweep` needs of MPI, behind one C entry point, so that the chladni
// executable does not link libmpi. The program opens the module only when an MPI launcher started
// it with more than one process (process_group.cpp).
#include <cstdint>

/// The module's file name, in the modules folder (module_path.hpp).
#define CHLADNI_MPI_MODULE_FILE "libchladni_mpi.so"
/// The entry point, looked up with dlsym().
#define CHLADNI_MPI_GROUP_ENTRY_SYMBOL "chladni_mpi_group_entry"
/// Raised whenever chladni_mpi_group changes.
#define CHLADNI_MPI_GROUP_API_VERSION 1

/// What the module gives the program. `api_version` stays first in every version.
struct chladni_mpi_group {
  std::uint32_t api_version;  ///< CHLADNI_MPI_GROUP_API_VERSION of the module's headers
  /// Starts MPI with MPI_THREAD_FUNNELED (worker threads solve points; only the main thread
  /// calls MPI) and gives this process's rank and the number of processes. Returns nullptr, or
  /// why MPI cannot serve (then MPI is left as it is for finish()).
  const char* (*start)(int* rank, int* size);
  /// The sum of `value` over every process (MPI_Allreduce on MPI_COMM_WORLD); waits for all.
  long long (*sum_all)(long long value);
  /// MPI_Finalize, unless MPI is finalised already.
  void (*finish)();
  /// MPI_Abort(MPI_COMM_WORLD, code): ends every process.
  void (*abort)(int code);
};

using chladni_mpi_group_entry_fn = const chladni_mpi_group* (*)();
