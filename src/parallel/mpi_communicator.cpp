#include "parallel/mpi_communicator.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstring>
#include <cstdlib>
#include <stdexcept>

namespace cdem {
namespace {

class Timed {
 public:
  explicit Timed(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Timed() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

template <class T>
MPI_Datatype mpi_type();
template <>
MPI_Datatype mpi_type<double>() { return MPI_DOUBLE; }
template <>
MPI_Datatype mpi_type<std::uint32_t>() { return MPI_UINT32_T; }
template <>
MPI_Datatype mpi_type<std::uint8_t>() { return MPI_UINT8_T; }

// MPI counts and offsets are int: a gather of more values stops with a message, never wraps.
int checked_count(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw std::length_error("an MPI gather of more than 2^31 - 1 values: use more ranks or a coarser specimen");
  return static_cast<int>(n);
}

std::vector<int> offsets_of(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size() + 1, 0);
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) offsets[r + 1] = checked_count(total += static_cast<std::size_t>(counts[r]));
  return offsets;
}

template <class T>
std::vector<T> gather_all(std::span<const T> mine, int size) {
  int count = checked_count(mine.size());
  std::vector<int> counts(size);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  const std::vector<int> offsets = offsets_of(counts);
  std::vector<T> all(static_cast<std::size_t>(offsets[size]));
  MPI_Allgatherv(mine.data(), count, mpi_type<T>(), all.data(), counts.data(), offsets.data(), mpi_type<T>(),
                 MPI_COMM_WORLD);
  return all;
}

}  // namespace

MpiCommunicator::MpiCommunicator() {
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

void MpiCommunicator::max(std::span<double> values) const {
  const Timed t(seconds_);
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}

void MpiCommunicator::sum(std::span<std::int64_t> values) const {
  const Timed t(seconds_);
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
}

namespace {

// The buffer of max_and_sum, one element of its own type (so that no reduction algorithm splits
// it): the two counts, the maxima, the sums (8 bytes each).
void max_then_sum(void* in, void* inout, int* elements, MPI_Datatype*) {
  if (*elements != 1) return;  // never: the buffer is one element
  std::int64_t counts[2];
  std::memcpy(counts, in, sizeof counts);
  const char* x = static_cast<const char*>(in) + sizeof counts;
  char* y = static_cast<char*>(inout) + sizeof counts;
  for (std::int64_t k = 0; k < counts[0]; ++k, x += 8, y += 8) {
    double a, b;
    std::memcpy(&a, x, 8);
    std::memcpy(&b, y, 8);
    b = std::max(a, b);
    std::memcpy(y, &b, 8);
  }
  for (std::int64_t k = 0; k < counts[1]; ++k, x += 8, y += 8) {
    std::int64_t a, b;
    std::memcpy(&a, x, 8);
    std::memcpy(&b, y, 8);
    b += a;
    std::memcpy(y, &b, 8);
  }
}

}  // namespace

void MpiCommunicator::max_and_sum(std::span<double> maxima, std::span<std::int64_t> sums) const {
  const Timed t(seconds_);
  static MPI_Op op = [] {
    MPI_Op o;
    MPI_Op_create(&max_then_sum, 1, &o);
    return o;
  }();
  const std::int64_t counts[2] = {static_cast<std::int64_t>(maxima.size()), static_cast<std::int64_t>(sums.size())};
  std::vector<char> buffer(sizeof counts + 8 * (maxima.size() + sums.size()));
  std::memcpy(buffer.data(), counts, sizeof counts);
  std::memcpy(buffer.data() + sizeof counts, maxima.data(), 8 * maxima.size());
  std::memcpy(buffer.data() + sizeof counts + 8 * maxima.size(), sums.data(), 8 * sums.size());
  MPI_Datatype whole;
  MPI_Type_contiguous(static_cast<int>(buffer.size()), MPI_BYTE, &whole);
  MPI_Type_commit(&whole);
  MPI_Allreduce(MPI_IN_PLACE, buffer.data(), 1, whole, op, MPI_COMM_WORLD);
  MPI_Type_free(&whole);
  std::memcpy(maxima.data(), buffer.data() + sizeof counts, 8 * maxima.size());
  std::memcpy(sums.data(), buffer.data() + sizeof counts + 8 * maxima.size(), 8 * sums.size());
}

std::vector<double> MpiCommunicator::all_gather(std::span<const double> mine) const {
  const Timed t(seconds_);
  return gather_all(mine, size_);
}
std::vector<std::uint32_t> MpiCommunicator::all_gather(std::span<const std::uint32_t> mine) const {
  const Timed t(seconds_);
  return gather_all(mine, size_);
}
std::vector<std::uint8_t> MpiCommunicator::all_gather(std::span<const std::uint8_t> mine) const {
  const Timed t(seconds_);
  return gather_all(mine, size_);
}

std::vector<double> MpiCommunicator::gather_to_first(std::span<const double> mine) const {
  const Timed t(seconds_);
  int count = checked_count(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size_));
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> all;
  std::vector<int> offsets(counts.size() + 1, 0);
  if (rank_ == 0) {
    offsets = offsets_of(counts);
    all.resize(static_cast<std::size_t>(offsets.back()));
  }
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

void MpiCommunicator::exchange(std::span<const int> to, const std::vector<std::vector<double>>& out,
                               std::span<const int> from, std::vector<std::vector<double>>& in) const {
  const Timed t(seconds_);
  std::vector<MPI_Request> requests;
  requests.reserve(to.size() + from.size());
  for (std::size_t k = 0; k < from.size(); ++k) {
    requests.emplace_back();
    MPI_Irecv(in[k].data(), static_cast<int>(in[k].size()), MPI_DOUBLE, from[k], 7, MPI_COMM_WORLD, &requests.back());
  }
  for (std::size_t k = 0; k < to.size(); ++k) {
    requests.emplace_back();
    MPI_Isend(out[k].data(), static_cast<int>(out[k].size()), MPI_DOUBLE, to[k], 7, MPI_COMM_WORLD, &requests.back());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);  // OpenMP threads never call MPI
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void abort_all_ranks(int status) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size > 1) MPI_Abort(MPI_COMM_WORLD, status);
  MPI_Finalize();
  std::exit(status);
}

}  // namespace cdem
