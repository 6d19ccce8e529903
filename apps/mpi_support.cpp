#include "mpi_support.hpp"

#include <cstdlib>
#include <nlohmann/json.hpp>

#ifdef RBFNAV_WITH_MPI
#include <mpi.h>
#endif

namespace rbfnav::app {

#ifdef RBFNAV_WITH_MPI

MpiContext mpi_start() {
  MpiContext ctx;
  // Started by mpirun (OpenMPI, or a PMI launcher such as srun)?
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK")) return ctx;
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &ctx.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ctx.size);
  ctx.active = true;
  return ctx;
}

bool mpi_all(const MpiContext& ctx, bool ok) {
  if (!ctx.active) return ok;
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

void mpi_gather_runs(const MpiContext& ctx, const SweepPlan& plan, const std::string& dir) {
  if (!ctx.active || ctx.size == 1) return;
  if (ctx.rank != 0) {
    nlohmann::json runs = nlohmann::json::object();
    for (const SweepRun* r : plan.share({ctx.rank, ctx.size}))
      for (const auto& [name, content] : finished_run_files(dir, r->id)) runs[r->id][name] = content;
    const std::string blob = runs.dump();
    const unsigned long long n = blob.size();
    MPI_Send(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, 1, MPI_COMM_WORLD);
    MPI_Send(blob.data(), static_cast<int>(n), MPI_CHAR, 0, 2, MPI_COMM_WORLD);
    return;
  }
  for (int r = 1; r < ctx.size; ++r) {
    unsigned long long n = 0;
    MPI_Recv(&n, 1, MPI_UNSIGNED_LONG_LONG, r, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    std::string blob(n, '\0');
    MPI_Recv(blob.data(), static_cast<int>(n), MPI_CHAR, r, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const nlohmann::json runs = nlohmann::json::parse(blob);  // named: items() refers to it
    for (const auto& [id, files] : runs.items()) {
      std::vector<std::pair<std::string, std::string>> list;
      for (const auto& [name, content] : files.items()) list.emplace_back(name, content.get<std::string>());
      store_finished_run(dir, id, list);
    }
  }
}

void mpi_finish(const MpiContext& ctx) {
  if (ctx.active) MPI_Finalize();
}

#else

MpiContext mpi_start() { return {}; }
bool mpi_all(const MpiContext&, bool ok) { return ok; }
void mpi_gather_runs(const MpiContext&, const SweepPlan&, const std::string&) {}
void mpi_finish(const MpiContext&) {}

#endif

}  // namespace rbfnav::app
