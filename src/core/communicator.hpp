// What the solver asks of the ranks that share one simulation (docs/design.md "MPI"): collective
// reductions and gathers, and the exchange with the ranks it shares particles with. The serial
// implementation is one rank; src/parallel/ implements it over MPI. Core states the interface so
// that no stage before the app includes mpi.h, and a build without MPI works as before.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace cdem {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;

  // In place, element-wise over the ranks; every rank gets the result.
  virtual void max(std::span<double> values) const = 0;
  virtual void sum(std::span<std::int64_t> values) const = 0;
  // Both at once: one round of messages where two would wait twice (the solver's one per step).
  virtual void max_and_sum(std::span<double> maxima, std::span<std::int64_t> sums) const {
    max(maxima);
    sum(sums);
  }

  // Every rank's `mine`, in rank order, on every rank (counts may differ between ranks).
  virtual std::vector<double> all_gather(std::span<const double> mine) const = 0;
  virtual std::vector<std::uint32_t> all_gather(std::span<const std::uint32_t> mine) const = 0;
  virtual std::vector<std::uint8_t> all_gather(std::span<const std::uint8_t> mine) const = 0;
  // The same on the first rank only; the others get nothing (what only the first rank writes,
  // without a copy of the whole on every rank).
  virtual std::vector<double> gather_to_first(std::span<const double> mine) const {
    std::vector<double> all = all_gather(mine);
    if (rank() != 0) return {};
    return all;
  }

  // Point to point: out[k] goes to rank to[k], in[k] (whose size the receiver knows and has set)
  // comes from rank from[k]. Returns when everything has arrived.
  virtual void exchange(std::span<const int> to, const std::vector<std::vector<double>>& out, std::span<const int> from,
                        std::vector<std::vector<double>>& in) const = 0;

  // Seconds spent inside the calls above (waiting included), since the start.
  virtual double seconds() const = 0;
};

// One rank: reductions are the identity, gathers return `mine`.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void max(std::span<double>) const override {}
  void sum(std::span<std::int64_t>) const override {}
  std::vector<double> all_gather(std::span<const double> mine) const override { return {mine.begin(), mine.end()}; }
  std::vector<std::uint32_t> all_gather(std::span<const std::uint32_t> mine) const override {
    return {mine.begin(), mine.end()};
  }
  std::vector<std::uint8_t> all_gather(std::span<const std::uint8_t> mine) const override {
    return {mine.begin(), mine.end()};
  }
  void exchange(std::span<const int>, const std::vector<std::vector<double>>&, std::span<const int>,
                std::vector<std::vector<double>>&) const override {}
  double seconds() const override { return 0; }
};

inline std::shared_ptr<const Communicator> serial_communicator() { return std::make_shared<SerialCommunicator>(); }

}  // namespace cdem
