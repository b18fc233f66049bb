#include "brash/app/cli/ranks.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "brash/app/errors.h"

#ifdef BRASH_HAVE_MPI
#include <mpi.h>
#endif

namespace brash::app {
namespace {

Ranks g_ranks;

// The rank count an MPI launcher announced, 0 where none started the program.
int launched_size() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(var)) return std::max(1, std::atoi(v));
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

}  // namespace

bool built_with_mpi() {
#ifdef BRASH_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Ranks start_ranks(int* argc, char*** argv) {
  const int launched = launched_size();
  if (launched == 0) return g_ranks;
#ifdef BRASH_HAVE_MPI
  MPI_Init(argc, argv);
  g_ranks.mpi = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_ranks.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_ranks.size);
#else
  (void)argc, (void)argv;
  if (launched > 1) {
    throw InputError("started by an MPI launcher with " + std::to_string(launched) +
                     " ranks, but this brash was built without MPI (install libopenmpi-dev and "
                     "rebuild; CMake finds it with -DBRASH_MPI=ON, the default): every rank would run "
                     "the whole command");
  }
#endif
  return g_ranks;
}

const Ranks& ranks() { return g_ranks; }

void ranks_barrier() {
#ifdef BRASH_HAVE_MPI
  if (g_ranks.mpi) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

std::vector<int> ranks_sum(const std::vector<int>& values) {
  std::vector<int> out = values;
#ifdef BRASH_HAVE_MPI
  if (g_ranks.mpi && !values.empty())
    MPI_Allreduce(values.data(), out.data(), int(values.size()), MPI_INT, MPI_SUM, MPI_COMM_WORLD);
#endif
  return out;
}

std::vector<std::vector<double>> ranks_gather(const std::vector<double>& values) {
#ifdef BRASH_HAVE_MPI
  if (g_ranks.mpi && g_ranks.size > 1) {
    const int n = int(values.size());
    std::vector<int> counts(std::size_t(g_ranks.size)), offsets(std::size_t(g_ranks.size), 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<double> all;
    if (g_ranks.rank == 0) {
      for (std::size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
      all.resize(std::size_t(offsets.back() + counts.back()));
    }
    MPI_Gatherv(values.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
                MPI_COMM_WORLD);
    std::vector<std::vector<double>> out;
    if (g_ranks.rank == 0)
      for (std::size_t r = 0; r < counts.size(); ++r)
        out.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
    return out;
  }
#endif
  return {values};
}

void stop_ranks() {
#ifdef BRASH_HAVE_MPI
  if (g_ranks.mpi) MPI_Finalize();
  g_ranks.mpi = false;
#endif
}

void abort_ranks(int code) {
#ifdef BRASH_HAVE_MPI
  if (g_ranks.mpi && g_ranks.size > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace brash::app
