#include "core/exact_sum.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace cdem {
namespace {

constexpr int kBase = 32;
constexpr std::int64_t kMask = (std::int64_t{1} << kBase) - 1;
constexpr std::int64_t kNormalizeEvery = std::int64_t{1} << 30;
__extension__ typedef unsigned __int128 Uint128;  // GCC's and clang's; -Wpedantic asks for the marker

}  // namespace

void ExactSum::add(double x) {
  if (!std::isfinite(x)) {
    ++non_finite_;
    return;
  }
  if (x == 0) return;
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const bool negative = bits >> 63;
  const int biased = static_cast<int>(bits >> 52 & 0x7ff);
  std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  int shift = 0;  // x = mantissa x 2^(shift - 1074)
  if (biased == 0) {
    shift = 0;  // subnormal
  } else {
    mantissa |= std::uint64_t{1} << 52;
    shift = biased - 1;
  }
  const int digit = shift / kBase, offset = shift % kBase;
  // mantissa << offset spans up to 53 + 31 = 84 bits: three digits.
  const Uint128 wide = static_cast<Uint128>(mantissa) << offset;
  const std::int64_t sign = negative ? -1 : 1;
  for (int d = 0; d < 3 && digit + d < kDigits; ++d)
    digit_[digit + d] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(wide >> (kBase * d)) & kMask);
  if (++pending_ >= kNormalizeEvery) normalize();
}

void ExactSum::normalize() {
  std::int64_t carry = 0;
  for (int d = 0; d < kDigits; ++d) {
    const std::int64_t v = digit_[d] + carry;
    // Floor division by 2^32 (an arithmetic shift), so that every digit but the last lies in [0, 2^32).
    carry = v >> kBase;
    digit_[d] = v & kMask;
  }
  digit_[kDigits - 1] += carry << kBase;  // the sign stays in the last digit
  pending_ = 0;
}

void ExactSum::merge(const ExactSum& other) {
  ExactSum o = other;
  o.normalize();
  normalize();
  for (int d = 0; d < kDigits; ++d) digit_[d] += o.digit_[d];
  non_finite_ += o.non_finite_;
  pending_ = 2;
}

std::array<std::int64_t, ExactSum::kDigits + 1> ExactSum::digits() const {
  ExactSum s = *this;
  s.normalize();
  std::array<std::int64_t, kDigits + 1> out{};
  for (int d = 0; d < kDigits; ++d) out[d] = s.digit_[d];
  out[kDigits] = s.non_finite_;
  return out;
}

ExactSum ExactSum::from_digits(std::span<const std::int64_t> digits) {
  ExactSum s;
  for (int d = 0; d < kDigits && d < static_cast<int>(digits.size()); ++d) s.digit_[d] = digits[d];
  if (digits.size() > static_cast<std::size_t>(kDigits)) s.non_finite_ = digits[kDigits];
  s.pending_ = kNormalizeEvery - 1;  // digits from a sum of up to 2^31 ranks' digits: propagate at once
  s.normalize();
  return s;
}

double ExactSum::value() const {
  if (non_finite_ > 0) return std::numeric_limits<double>::quiet_NaN();
  ExactSum s = *this;
  s.normalize();
  // Two's complement: a negative total is rounded as its magnitude.
  const bool negative = s.digit_[kDigits - 1] < 0;
  if (negative) {
    std::int64_t borrow = 0;  // magnitude = -(total): negate digit by digit
    for (int d = 0; d < kDigits; ++d) {
      std::int64_t v = -s.digit_[d] - borrow;
      borrow = 0;
      if (d < kDigits - 1 && v < 0) {
        v += std::int64_t{1} << kBase;
        borrow = 1;
      }
      s.digit_[d] = v;
    }
  }
  int top = kDigits - 1;
  while (top >= 0 && s.digit_[top] == 0) --top;
  if (top < 0) return 0.0;
  // The top three digits (at least 65 significant bits) and a sticky bit for everything below:
  // one rounding of that 96-bit integer gives the correctly rounded total.
  Uint128 m = 0;
  for (int d = top; d > top - 3; --d)
    m = m << kBase | static_cast<std::uint64_t>(d >= 0 ? s.digit_[d] : 0);
  bool sticky = false;
  for (int d = top - 3; d >= 0; --d) sticky = sticky || s.digit_[d] != 0;
  if (sticky) m |= 1;
  const int exponent = kBase * (top - 2) - 1074;
  const double magnitude = std::ldexp(static_cast<double>(m), exponent);
  return negative ? -magnitude : magnitude;
}

}  // namespace cdem
