// The exact sum: one rounding at the end, so that the order of the terms (threads, ranks) cannot
// change a bit, and the digits that travel between ranks give back the same sum.
#include "core/exact_sum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace cdem {
namespace {

double exact_sum(const std::vector<double>& terms) {
  ExactSum s;
  for (double x : terms) s.add(x);
  return s.value();
}

TEST(ExactSum, KeepsWhatCancellationLosesInDoubles) {
  EXPECT_EQ(exact_sum({1e100, 1.0, -1e100}), 1.0);  // a double sum in this order gives 0
  EXPECT_EQ(exact_sum({0.1, 0.2, -0.3}), std::ldexp(1.0, -55));  // the doubles' exact sum (5.55e-17 in doubles)
  EXPECT_EQ(exact_sum({-3.5, 1.25}), -2.25);
  EXPECT_EQ(exact_sum({7.0, -7.0}), 0.0);
  EXPECT_EQ(exact_sum({}), 0.0);
}

TEST(ExactSum, RoundsOnceToTheNearest) {
  const double u = std::ldexp(1.0, -53);  // half an ulp of 1
  // 1 + u is a tie (to even: 1); anything above the tie rounds up, whatever order the terms come in.
  EXPECT_EQ(exact_sum({1.0, u}), 1.0);
  EXPECT_EQ(exact_sum({1.0, u, std::ldexp(1.0, -80)}), 1.0 + 2 * u);
  EXPECT_EQ(exact_sum({std::ldexp(1.0, -80), u, 1.0}), 1.0 + 2 * u);
  EXPECT_EQ(exact_sum({1.0 + 2 * u, u}), 1.0 + 4 * u);  // a tie to even, upwards
  EXPECT_EQ(exact_sum({-1.0, -u, -std::ldexp(1.0, -80)}), -1.0 - 2 * u);
  EXPECT_EQ(exact_sum({5e-324, 5e-324}), 1e-323);  // subnormals are exact too
  EXPECT_EQ(exact_sum({1e308, 1e308, -1e308}), 1e308);  // an intermediate beyond DBL_MAX is fine
  EXPECT_TRUE(std::isnan(exact_sum({1.0, std::nan(""), 2.0})));
  EXPECT_TRUE(std::isnan(exact_sum({INFINITY})));
}

TEST(ExactSum, TheOrderOfTheTermsChangesNoBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-40, 40);
  std::vector<double> terms(20000);
  for (double& x : terms) x = std::ldexp(mantissa(rng), exponent(rng));
  const double forward = exact_sum(terms);
  double naive_spread = 0;
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(terms.begin(), terms.end(), rng);
    EXPECT_EQ(exact_sum(terms), forward);
    double naive = 0;
    for (double x : terms) naive += x;
    naive_spread = std::max(naive_spread, std::abs(naive - forward));
  }
  EXPECT_GT(naive_spread, 0) << "the test needs terms whose double sum depends on the order";
  // Against a long double sum of the sorted magnitudes (close to exact here).
  std::sort(terms.begin(), terms.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  long double reference = 0;
  for (double x : terms) reference += x;
  EXPECT_NEAR(forward, static_cast<double>(reference), 1e-15 * std::abs(forward) + 1e-300);
}

TEST(ExactSum, DigitsAddedAcrossRanksGiveTheWholeSum) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1e3);
  std::vector<double> terms(3000);
  for (double& x : terms) x = g(rng) * std::exp(g(rng) * 1e-2);
  // Three "ranks" of unequal shares, their digits added word by word as MPI_SUM does.
  ExactSum part[3];
  for (std::size_t i = 0; i < terms.size(); ++i) part[i % 7 < 1 ? 0 : (i % 7 < 4 ? 1 : 2)].add(terms[i]);
  std::array<std::int64_t, ExactSum::kDigits + 1> words{};
  for (const ExactSum& p : part) {
    const auto d = p.digits();
    for (std::size_t k = 0; k < words.size(); ++k) words[k] += d[k];
  }
  EXPECT_EQ(ExactSum::from_digits(words).value(), exact_sum(terms));
  ExactSum merged = part[2];
  merged.merge(part[0]);
  merged.merge(part[1]);
  EXPECT_EQ(merged.value(), exact_sum(terms));
}

}  // namespace
}  // namespace cdem
