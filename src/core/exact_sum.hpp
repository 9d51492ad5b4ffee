// A sum of doubles that is exact until its one final rounding, so that it does not depend on the
// order of its terms: the same figure from one thread or eight, from one MPI rank or four.
// A long fixed-point accumulator (Kulisch & Miranker 1981, "Computer arithmetic in theory and
// practice"): every finite double is an integer multiple of 2^-1074, held here in base-2^32 digits
// stored in signed 64-bit words, so that 2^30 terms add before the carries must be propagated.
#pragma once
#include <array>
#include <cstdint>
#include <span>

namespace cdem {

class ExactSum {
 public:
  static constexpr int kDigits = 68;  // 32 x 68 = 2176 bits: 2^-1074 ... 2^1024 and 2^78 terms of carry

  void add(double x);
  // Another sum's terms, as if they had been added here.
  void merge(const ExactSum& other);
  // The sum rounded once to the nearest double (ties to even). Infinite or NaN terms give NaN.
  double value() const;

  // The digits, carries propagated: what one rank sends another (merge them by adding digit-wise,
  // as MPI_SUM on int64 does, then `from_digits`).
  std::array<std::int64_t, kDigits + 1> digits() const;  // the last word counts the non-finite terms
  static ExactSum from_digits(std::span<const std::int64_t> digits);

 private:
  void normalize();
  std::array<std::int64_t, kDigits> digit_{};
  std::int64_t non_finite_ = 0;
  std::int64_t pending_ = 0;  // terms added since the last normalize()
};

}  // namespace cdem
