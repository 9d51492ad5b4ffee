// The Communicator over MPI_COMM_WORLD (Open MPI). Built only with -DCDEM_MPI=ON.
#pragma once
#include "core/communicator.hpp"

namespace cdem {

class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator();
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void max(std::span<double> values) const override;
  void sum(std::span<std::int64_t> values) const override;
  void max_and_sum(std::span<double> maxima, std::span<std::int64_t> sums) const override;
  std::vector<double> all_gather(std::span<const double> mine) const override;
  std::vector<std::uint32_t> all_gather(std::span<const std::uint32_t> mine) const override;
  std::vector<std::uint8_t> all_gather(std::span<const std::uint8_t> mine) const override;
  std::vector<double> gather_to_first(std::span<const double> mine) const override;
  void exchange(std::span<const int> to, const std::vector<std::vector<double>>& out, std::span<const int> from,
                std::vector<std::vector<double>>& in) const override;
  double seconds() const override { return seconds_; }

 private:
  int rank_ = 0, size_ = 1;
  mutable double seconds_ = 0;
};

// MPI_Init_thread and MPI_Finalize around the program (a no-op object without MPI).
struct MpiSession {
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

// Stops every rank with this exit status (after this rank printed its message).
[[noreturn]] void abort_all_ranks(int status);

}  // namespace cdem
