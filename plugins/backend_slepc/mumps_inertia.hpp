#pragma once
// The completeness check's count for the slepc backend: the inertia of K − σM from MUMPS's
// symmetric indefinite LDLᵀ (with pivoting), over the whole distributed pencil, as SLEPc's own
// spectrum slicing counts it.
#include <petscsys.h>  // before mpi.h: keeps MPI's C++ bindings out

#include <utility>

#include "backend_slepc/distributed_pencil.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni {

/// Collective over `comm`: every process of the pencil calls it with the same σ.
InertiaCount mumps_inertia(const DistributedPencil& pencil, double sigma, MPI_Comm comm);

}  // namespace chladni
