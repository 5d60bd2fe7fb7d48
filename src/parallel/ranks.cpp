#include "parallel/ranks.hpp"

#include <mpi.h>
#if __has_include(<mpi-ext.h>)
#include <mpi-ext.h> // Open MPI's extensions: MPIX_Query_cuda_support, MPIX_Query_rocm_support
#endif

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace tensio::parallel {

namespace {

bool initialised = false; // by this Session (not started by a launcher: false)
int this_rank = 0;
int ranks = 1;

// Whether a launcher started this process: Open MPI's, PMI's (MPICH, Slurm) or PMIx's variables.
bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v) != nullptr)
      return true;
  return false;
}

void check(int status, const char* what) {
  if (status != MPI_SUCCESS)
    throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

std::vector<int> offsets(const std::vector<int>& counts) {
  std::vector<int> o(counts.size(), 0);
  std::partial_sum(counts.begin(), counts.end() - 1, o.begin() + 1);
  return o;
}

template <class T>
std::vector<T> gather(const std::vector<T>& values, MPI_Datatype type) {
  if (!initialised)
    return values;
  const int mine = static_cast<int>(values.size());
  std::vector<int> counts(ranks);
  check(MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "Allgather");
  const auto at = offsets(counts);
  std::vector<T> all(static_cast<std::size_t>(at.back() + counts.back()));
  check(MPI_Allgatherv(values.data(), mine, type, all.data(), counts.data(), at.data(), type,
                       MPI_COMM_WORLD),
        "Allgatherv");
  return all;
}

template <class T>
T reduce(T value, MPI_Datatype type, MPI_Op op) {
  if (!initialised)
    return value;
  T out{};
  check(MPI_Allreduce(&value, &out, 1, type, op, MPI_COMM_WORLD), "Allreduce");
  return out;
}

} // namespace

Session::Session(int* argc, char*** argv) {
  int already = 0;
  MPI_Initialized(&already);
  if (already || !launched())
    return;
  int provided = 0;
  // Only the main thread calls MPI; the OpenMP threads run kernels.
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "Init_thread");
  initialised = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &this_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
}

Session::~Session() {
  if (initialised)
    MPI_Finalize();
  initialised = false;
}

int rank() {
  return this_rank;
}
int size() {
  return ranks;
}

std::string library() {
  if (!initialised)
    return "none";
  char name[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(name, &length);
  std::string s(name, static_cast<std::size_t>(length));
  const auto end = s.find_first_of(",\n");
  return end == std::string::npos ? s : s.substr(0, end);
}

bool takes_device_pointers(const std::string& gpu_interface) {
  if (const char* forced = std::getenv("TENSIO_MPI_DEVICE_BUFFERS"))
    return std::string(forced) == "1";
  if (!initialised)
    return false;
#if defined(MPIX_CUDA_AWARE_SUPPORT) && MPIX_CUDA_AWARE_SUPPORT
  if (gpu_interface == "cuda")
    return MPIX_Query_cuda_support() == 1;
#endif
#if defined(MPIX_ROCM_AWARE_SUPPORT) && MPIX_ROCM_AWARE_SUPPORT
  if (gpu_interface == "hip")
    return MPIX_Query_rocm_support() == 1;
#endif
  (void)gpu_interface;
  return false;
}

double max(double value) {
  return reduce(value, MPI_DOUBLE, MPI_MAX);
}
double min(double value) {
  return reduce(value, MPI_DOUBLE, MPI_MIN);
}
double sum(double value) {
  return reduce(value, MPI_DOUBLE, MPI_SUM);
}
long sum(long value) {
  return reduce(value, MPI_LONG, MPI_SUM);
}

void sum(std::vector<long>& values) {
  if (initialised)
    check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_LONG,
                        MPI_SUM, MPI_COMM_WORLD),
          "Allreduce");
}

void sum(std::vector<double>& values) {
  if (initialised)
    check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                        MPI_SUM, MPI_COMM_WORLD),
          "Allreduce");
}

void max(std::vector<double>& values) {
  if (initialised)
    check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                        MPI_MAX, MPI_COMM_WORLD),
          "Allreduce");
}

void exchange(const double* send, const std::vector<int>& send_counts, double* recv,
              const std::vector<int>& recv_counts) {
  if (!initialised) {
    std::copy(send, send + send_counts[0], recv);
    return;
  }
  const auto send_at = offsets(send_counts), recv_at = offsets(recv_counts);
  check(MPI_Alltoallv(send, send_counts.data(), send_at.data(), MPI_DOUBLE, recv,
                      recv_counts.data(), recv_at.data(), MPI_DOUBLE, MPI_COMM_WORLD),
        "Alltoallv");
}

std::vector<double> exchange(const std::vector<double>& send, const std::vector<int>& send_counts,
                             std::vector<int>& recv_counts) {
  recv_counts.assign(static_cast<std::size_t>(ranks), 0);
  if (initialised)
    check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT,
                       MPI_COMM_WORLD),
          "Alltoall");
  else
    recv_counts = send_counts;
  std::vector<double> recv(
      static_cast<std::size_t>(std::accumulate(recv_counts.begin(), recv_counts.end(), 0)));
  exchange(send.data(), send_counts, recv.data(), recv_counts);
  return recv;
}

std::vector<double> all_gather(const std::vector<double>& values) {
  return gather(values, MPI_DOUBLE);
}
std::vector<int> all_gather(const std::vector<int>& values) {
  return gather(values, MPI_INT);
}

void abort(int status) {
  if (initialised)
    MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

} // namespace tensio::parallel
