// MPI for `rbfnav sweep` across machines, compiled in with RBFNAV_WITH_MPI
// (OpenMPI). Without it, or when not started by mpirun, every call is the
// one-process case. MPI is initialised only by a sweep under mpirun.
#pragma once

#include <string>

#include "rbfnav/experiment/sweep.hpp"

namespace rbfnav::app {

struct MpiContext {
  int rank = 0;
  int size = 1;
  bool active = false;  ///< MPI initialised (started by mpirun, built with MPI)
};

/// Initialises MPI if the process was started by mpirun (and MPI is built in).
MpiContext mpi_start();
/// True on every rank if `ok` is true on every rank.
bool mpi_all(const MpiContext& ctx, bool ok);
/// Ships every rank's finished runs (the files the summary reads) to rank 0,
/// which stores those it does not already see (a filesystem not shared).
void mpi_gather_runs(const MpiContext& ctx, const SweepPlan& plan, const std::string& dir);
void mpi_finish(const MpiContext& ctx);

}  // namespace rbfnav::app
