// The MPI layer (variants/common/mpi_world.hpp): Open MPI where the build found it, else one
// rank.
#include "variants/common/mpi_world.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#if MPS_HAVE_MPI
#include <mpi.h>
#endif

namespace mps::mpi {

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

#if MPS_HAVE_MPI

namespace {
bool started = false;
int world_rank = 0, world_size = 1;

void finalize_at_exit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

int checked_count(std::size_t n) {
  if (n > static_cast<std::size_t>(INT32_MAX)) {
    std::fprintf(stderr, "rank %d: error: an MPI message of %zu bytes is over MPI's int count\n",
                 world_rank, n);
    abort_job(1);
  }
  return static_cast<int>(n);
}
}  // namespace

bool built_with_mpi() {
  return true;
}

void init() {
  if (started) return;
  int already = 0;
  MPI_Initialized(&already);
  if (!already) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit(finalize_at_exit);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_size);
  started = true;
}

bool initialized() {
  return started;
}
int rank() {
  return world_rank;
}
int size() {
  return world_size;
}

std::string library_version() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(text, &length);
  std::string s(text, strnlen(text, static_cast<std::size_t>(length)));  // length may count a NUL
  if (const auto end = s.find_first_of("\r\n"); end != std::string::npos) s.resize(end);
  return s;
}

void abort_job(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  if (started && world_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

double wall_time() {
  return MPI_Wtime();
}

ExchangeTimes all_to_all(const std::vector<std::vector<char>>& send,
                         std::vector<std::vector<char>>& recv) {
  ExchangeTimes t;
  const int n = world_size;
  std::vector<int> send_counts(n), recv_counts(n), send_at(n), recv_at(n);
  std::size_t total_send = 0;
  for (int r = 0; r < n; ++r) send_counts[r] = checked_count(send[r].size());
  double t0 = MPI_Wtime();
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  t.wait_seconds = MPI_Wtime() - t0;
  std::size_t total_recv = 0;
  for (int r = 0; r < n; ++r) {
    send_at[r] = checked_count(total_send), total_send += send[r].size();
    recv_at[r] = checked_count(total_recv), total_recv += static_cast<std::size_t>(recv_counts[r]);
  }
  std::vector<char> out(total_send), in(total_recv);
  for (int r = 0; r < n; ++r)
    if (!send[r].empty()) std::memcpy(out.data() + send_at[r], send[r].data(), send[r].size());
  t0 = MPI_Wtime();
  MPI_Alltoallv(out.data(), send_counts.data(), send_at.data(), MPI_BYTE, in.data(),
                recv_counts.data(), recv_at.data(), MPI_BYTE, MPI_COMM_WORLD);
  t.transfer_seconds = MPI_Wtime() - t0;
  recv.assign(n, {});
  for (int r = 0; r < n; ++r)
    recv[r].assign(in.begin() + recv_at[r], in.begin() + recv_at[r] + recv_counts[r]);
  return t;
}

std::vector<char> all_gather(const std::vector<char>& mine) {
  const int n = world_size;
  int count = checked_count(mine.size());
  std::vector<int> counts(n), at(n);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (int r = 0; r < n; ++r) at[r] = checked_count(total), total += counts[r];
  std::vector<char> all(total);
  MPI_Allgatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), at.data(), MPI_BYTE,
                 MPI_COMM_WORLD);
  return all;
}

std::vector<double> all_gather(double mine) {
  std::vector<double> all(world_size);
  MPI_Allgather(&mine, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

double max_over_ranks(double v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return v;
}
double sum_over_ranks(double v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return v;
}
long long sum_over_ranks(long long v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return v;
}
int min_over_ranks(int v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return v;
}
void sum_over_ranks(std::vector<double>& v) {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), checked_count(v.size()), MPI_DOUBLE, MPI_SUM,
                MPI_COMM_WORLD);
}

void barrier() {
  if (started) MPI_Barrier(MPI_COMM_WORLD);
}

std::string broadcast(const std::string& s, int root) {
  if (!started) return s;
  long long n = static_cast<long long>(s.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD);
  std::string out = world_rank == root ? s : std::string(static_cast<std::size_t>(n), '\0');
  MPI_Bcast(out.data(), checked_count(out.size()), MPI_CHAR, root, MPI_COMM_WORLD);
  return out;
}

#else  // one rank, no MPI library

bool built_with_mpi() {
  return false;
}
void init() {}
bool initialized() {
  return false;
}
int rank() {
  return 0;
}
int size() {
  return 1;
}
std::string library_version() {
  return "";
}
void abort_job(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(code);
}
double wall_time() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
ExchangeTimes all_to_all(const std::vector<std::vector<char>>& send,
                         std::vector<std::vector<char>>& recv) {
  recv = send;
  return {};
}
std::vector<char> all_gather(const std::vector<char>& mine) {
  return mine;
}
std::vector<double> all_gather(double mine) {
  return {mine};
}
double max_over_ranks(double v) {
  return v;
}
double sum_over_ranks(double v) {
  return v;
}
long long sum_over_ranks(long long v) {
  return v;
}
int min_over_ranks(int v) {
  return v;
}
void sum_over_ranks(std::vector<double>&) {}
void barrier() {}
std::string broadcast(const std::string& s, int) {
  return s;
}

#endif

}  // namespace mps::mpi
