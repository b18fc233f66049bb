#pragma once
// The ranks of an MPI launch (docs/commands.md "Studies over ranks"; issue 32). One binary runs with
// and without `mpirun`: MPI is started only when an MPI launcher started the program (Open MPI's
// OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK in the environment) and this build has MPI
// (BRASH_MPI, found by CMake); otherwise the program is one rank. Only `brash study` spreads work
// over ranks today: its runs go round-robin to the ranks, each run on one rank.
#include <vector>

namespace brash::app {

struct Ranks {
  int rank = 0;
  int size = 1;
  bool mpi = false;  // MPI was started (size may still be 1)
};

// Starts MPI where a launcher started the program. Throws InputError where a launcher started it
// with more than one rank and this build has no MPI (each rank would run the whole command).
Ranks start_ranks(int* argc, char*** argv);
// The ranks start_ranks found (one rank before it is called).
const Ranks& ranks();
// Whether this build has MPI.
bool built_with_mpi();
// Collective over every rank (no-ops on one rank).
void ranks_barrier();
std::vector<int> ranks_sum(const std::vector<int>& values);  // the element-wise sum, on every rank
// Every rank's `values`, on rank 0 (in rank order; empty on the others).
std::vector<std::vector<double>> ranks_gather(const std::vector<double>& values);
// Ends MPI (after every rank's last collective); `abort_ranks` stops every rank with `code` after an
// error on this one, where the others would wait for it.
void stop_ranks();
[[noreturn]] void abort_ranks(int code);

}  // namespace brash::app
