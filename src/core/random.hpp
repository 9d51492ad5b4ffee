// A portable uniform draw: the same doubles on every platform and standard library
// (std::uniform_real_distribution is implementation-defined).
#pragma once
#include <cstdint>
#include <random>

namespace cdem {

class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double operator()(double a, double b) { return a + (b - a) * (*this)(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace cdem
