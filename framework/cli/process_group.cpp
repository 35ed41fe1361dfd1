#include "process_group.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "module_path.hpp"
#include "mpi/mpi_group_api.hpp"

namespace chladni::cli {
namespace {

// Open MPI, MPICH/Hydra and PMIx export the job size before the program starts.
int launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  return 1;
}

// The MPI module (mpi/mpi_group_api.hpp), opened for the life of the process; nullptr when this
// chladni has none. A module that is there but cannot be used is an error.
const chladni_mpi_group* open_mpi_module() {
  const std::string file = find_module(CHLADNI_MPI_MODULE_FILE);
  if (file.empty()) return nullptr;
  dlerror();
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw std::runtime_error(fmt::format("the MPI module '{}' cannot be loaded: {}", file,
                                         why ? why : "unknown dlopen error"));
  }
  const auto entry =
      reinterpret_cast<chladni_mpi_group_entry_fn>(dlsym(handle, CHLADNI_MPI_GROUP_ENTRY_SYMBOL));
  const chladni_mpi_group* group = entry ? entry() : nullptr;
  if (!group || group->api_version != CHLADNI_MPI_GROUP_API_VERSION)
    throw std::runtime_error(fmt::format(
        "the MPI module '{}' does not belong to this chladni (no entry point of version {})", file,
        CHLADNI_MPI_GROUP_API_VERSION));
  return group;
}

}  // namespace

int launcher_rank() {
  // Open MPI, MPICH/Hydra and PMIx launchers export the rank before the program starts.
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return 0;
}

SweepProcesses::SweepProcesses() {
  if (launcher_size() <= 1) return;
  mpi_ = open_mpi_module();
  if (!mpi_)
    throw std::runtime_error(
        "this chladni has no MPI module (" CHLADNI_MPI_MODULE_FILE
        " in its modules folder or on CHLADNI_MODULE_PATH), so `mpirun -np N chladni sweep` "
        "would compute every point N times; run it without mpirun, or rebuild with MPI "
        "(libopenmpi-dev)");
  if (const char* problem = mpi_->start(&group_.rank, &group_.size)) {
    mpi_->finish();
    throw std::runtime_error(problem);
  }
  group_.sum_all = mpi_->sum_all;
}

SweepProcesses::~SweepProcesses() {
  if (mpi_) mpi_->finish();
}

void SweepProcesses::abort(int code) {
  if (mpi_) mpi_->abort(code);
  std::exit(code);
}

}  // namespace chladni::cli
