// Several ranks in one process, one std::thread each, for testing what runs under MPI without
// mpirun: the collectives of Communicator over shared memory and a barrier.
#pragma once
#include <algorithm>
#include <barrier>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "core/communicator.hpp"

namespace cdem::testing {

class ThreadRanks {
 public:
  explicit ThreadRanks(int size)
      : size_(size), sync_(size), doubles_(size), integers_(size), words_(size), bytes_(size),
        mail_(static_cast<std::size_t>(size * size)) {}

  // Runs body(rank communicator) on `size` threads and waits for them.
  void run(const std::function<void(std::shared_ptr<const Communicator>)>& body) {
    std::vector<std::thread> threads;
    for (int r = 0; r < size_; ++r)
      threads.emplace_back([this, r, &body] { body(std::make_shared<Rank>(*this, r)); });
    for (auto& t : threads) t.join();
  }

 private:
  class Rank final : public Communicator {
   public:
    Rank(ThreadRanks& all, int rank) : all_(all), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return all_.size_; }
    void max(std::span<double> v) const override {
      reduce(all_.doubles_, v, [](double a, double b) { return std::max(a, b); });
    }
    void sum(std::span<std::int64_t> v) const override {
      reduce(all_.integers_, v, [](std::int64_t a, std::int64_t b) { return a + b; });
    }
    std::vector<double> all_gather(std::span<const double> mine) const override { return gather(all_.doubles_, mine); }
    std::vector<std::uint32_t> all_gather(std::span<const std::uint32_t> mine) const override {
      return gather(all_.words_, mine);
    }
    std::vector<std::uint8_t> all_gather(std::span<const std::uint8_t> mine) const override {
      return gather(all_.bytes_, mine);
    }
    void exchange(std::span<const int> to, const std::vector<std::vector<double>>& out, std::span<const int> from,
                  std::vector<std::vector<double>>& in) const override {
      for (std::size_t k = 0; k < to.size(); ++k) all_.mail_[static_cast<std::size_t>(rank_ * all_.size_ + to[k])] = out[k];
      all_.sync_.arrive_and_wait();
      for (std::size_t k = 0; k < from.size(); ++k) {
        const auto& got = all_.mail_[static_cast<std::size_t>(from[k] * all_.size_ + rank_)];
        std::copy_n(got.begin(), std::min(got.size(), in[k].size()), in[k].begin());
      }
      all_.sync_.arrive_and_wait();
    }
    double seconds() const override { return 0; }

   private:
    template <class T, class Op>
    void reduce(std::vector<std::vector<T>>& slots, std::span<T> v, Op op) const {
      slots[static_cast<std::size_t>(rank_)].assign(v.begin(), v.end());
      all_.sync_.arrive_and_wait();
      for (std::size_t i = 0; i < v.size(); ++i) {
        T x = slots[0][i];
        for (int r = 1; r < all_.size_; ++r) x = op(x, slots[static_cast<std::size_t>(r)][i]);
        v[i] = x;
      }
      all_.sync_.arrive_and_wait();
    }
    template <class T>
    std::vector<T> gather(std::vector<std::vector<T>>& slots, std::span<const T> mine) const {
      slots[static_cast<std::size_t>(rank_)].assign(mine.begin(), mine.end());
      all_.sync_.arrive_and_wait();
      std::vector<T> out;
      for (const auto& s : slots) out.insert(out.end(), s.begin(), s.end());
      all_.sync_.arrive_and_wait();
      return out;
    }
    ThreadRanks& all_;
    int rank_;
  };

  int size_;
  std::barrier<> sync_;
  std::vector<std::vector<double>> doubles_;
  std::vector<std::vector<std::int64_t>> integers_;
  std::vector<std::vector<std::uint32_t>> words_;
  std::vector<std::vector<std::uint8_t>> bytes_;
  std::vector<std::vector<double>> mail_;
};

}  // namespace cdem::testing
