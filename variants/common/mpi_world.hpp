// The MPI layer of the suite: MPI_COMM_WORLD's rank and size and the few collectives the hybrid
// variant needs, as plain byte and number exchanges; without MPI (built without Open MPI) one
// rank that exchanges with itself.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mps::mpi {

// Whether this build links an MPI library.
bool built_with_mpi();
// Whether mpirun (or another MPI launcher) started this process: its environment says so.
bool launched_by_mpirun();
// MPI_Init_thread (funneled: only the thread that calls MPI runs OpenMP regions) once; MPI_Finalize
// at exit. Without MPI, nothing.
void init();
bool initialized();
int rank();  // 0 before init()
int size();  // 1 before init()
// "Open MPI v4.1.4, ..." (the first line of MPI_Get_library_version), "" without MPI.
std::string library_version();
// Ends every rank of the job with this exit code (MPI_Abort), or exits this process.
[[noreturn]] void abort_job(int code);
double wall_time();

// Every rank sends send[r] (bytes) to rank r and receives from each rank into recv[r]. The
// counts go first (their alltoall is where a rank waits for the slowest: timed as wait_seconds),
// then the payload (timed as transfer_seconds).
struct ExchangeTimes {
  double wait_seconds = 0, transfer_seconds = 0;
};
ExchangeTimes all_to_all(const std::vector<std::vector<char>>& send,
                         std::vector<std::vector<char>>& recv);
// Every rank's bytes, concatenated in rank order.
std::vector<char> all_gather(const std::vector<char>& mine);
std::vector<double> all_gather(double mine);
double max_over_ranks(double v);
double sum_over_ranks(double v);
long long sum_over_ranks(long long v);
int min_over_ranks(int v);
// Element-wise sums of every rank's vector (all the same length), on every rank.
void sum_over_ranks(std::vector<double>& v);
// Every rank waits until all have come here.
void barrier();
// root's string on every rank.
std::string broadcast(const std::string& s, int root);

}  // namespace mps::mpi
