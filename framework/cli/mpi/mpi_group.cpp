// libchladni_mpi.so: MPI for `mpirun -np N chladni sweep` (mpi_group_api.hpp). It links MPI and
// nothing of chladni; the program opens it only under an MPI launch of several processes.
//
// The C interface only: Open MPI's mpi.h would otherwise pull in its C++ bindings' library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include "mpi_group_api.hpp"

namespace {

const char* start(int* rank, int* size) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED)
    return "the MPI library does not support threads (MPI_THREAD_FUNNELED)";
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  return nullptr;
}

long long sum_all(long long value) {
  long long total = 0;
  MPI_Allreduce(&value, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

void finish() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void abort_all(int code) { MPI_Abort(MPI_COMM_WORLD, code); }

}  // namespace

extern "C" __attribute__((visibility("default"))) const chladni_mpi_group*
chladni_mpi_group_entry() {
  static const chladni_mpi_group group{CHLADNI_MPI_GROUP_API_VERSION, start, sum_all, finish,
                                       abort_all};
  return &group;
}
