#pragma once
// The processes of a run. A program started by an MPI launcher (mpirun, srun) runs on the ranks
// of MPI_COMM_WORLD; started alone it is one rank and never initialises MPI. The collectives
// below are exact where the physics needs them to be (max, min, integer sums), and the identity
// on one rank. This file and ranks.cpp are the only ones that know MPI: no MPI type or header
// reaches the kernels or the GPU compilers.
#include <cstddef>
#include <string>
#include <vector>

namespace tensio::parallel {

// MPI for the lifetime of the program, when a launcher started it (its environment says so).
class Session {
public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

int rank();
int size();
inline bool distributed() {
  return size() > 1;
}
inline bool root() {
  return rank() == 0;
}
// The name of the MPI library, or "none" when the program runs without a launcher.
std::string library();

// Whether the MPI takes pointers to the memory of a GPU of this interface ("cuda" or "hip"; ""
// for a host backend: false) in its exchanges, so that halos need not be staged through host
// memory: Open MPI's MPIX_Query_cuda_support or MPIX_Query_rocm_support, where the library was
// built with them. TENSIO_MPI_DEVICE_BUFFERS=0 stages always; =1 passes device pointers always
// (only for an MPI known to take them; on a host backend they are host pointers).
bool takes_device_pointers(const std::string& gpu_interface);

double max(double value);
double min(double value);
// A sum over ranks of doubles: diagnostics only, its last bits depend on the ranks.
double sum(double value);
long sum(long value);
// Element-wise sums over ranks, in place (exact for integers).
void sum(std::vector<long>& values);
void sum(std::vector<double>& values);
// Element-wise maxima over ranks, in place (exact).
void max(std::vector<double>& values);

// Sends send[offset_r, offset_r + send_counts[r]) to rank r, the offsets being the prefix sums
// of send_counts, and returns what each rank sent here, concatenated in the order of the ranks;
// recv_counts receives how much came from each.
std::vector<double> exchange(const std::vector<double>& send, const std::vector<int>& send_counts,
                             std::vector<int>& recv_counts);
// The same where the counts are known on both sides (recv must hold sum(recv_counts) values).
void exchange(const double* send, const std::vector<int>& send_counts, double* recv,
              const std::vector<int>& recv_counts);
// Every rank's values, concatenated in the order of the ranks, on every rank.
std::vector<double> all_gather(const std::vector<double>& values);
std::vector<int> all_gather(const std::vector<int>& values);

// Ends every rank of the run with this exit status (after an error on one rank, which the others
// would otherwise wait for).
[[noreturn]] void abort(int status);

} // namespace tensio::parallel
