// Eight values at a time for the hot path of the laws (docs/performance.md): a pack of doubles,
// one lane per interaction of a fixed block of eight. std::experimental::simd (Parallelism TS v2,
// shipped with GCC) maps it onto one AVX-512 register where the build targets one, onto narrower
// registers otherwise. Every operation is lane by lane with IEEE semantics, so what a lane holds
// never depends on the other lanes of its block.
#pragma once
// GCC 12 warns that _mm512_sqrt_pd (avx512fintrin.h) reads an uninitialised value: its pass-through
// operand is _mm512_undefined_pd(), on purpose, under a full mask (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <experimental/simd>
#pragma GCC diagnostic pop
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/lane_count.hpp"
#include "core/vec3.hpp"

#if defined(__AVX512F__) && !defined(CDEM_PORTABLE_LANES)
#include <immintrin.h>
#define CDEM_AVX512_LANES 1
#endif

namespace cdem {

namespace stdx = std::experimental;

using Lanes = stdx::simd<double, stdx::simd_abi::deduce_t<double, kLanes>>;
using LaneMask = Lanes::mask_type;
using Vec3Lanes = Vec3Of<Lanes>;

#ifdef CDEM_AVX512_LANES
// One instruction (GCC 12's std::experimental::fma goes lane by lane through scalar code).
template <>
struct FusedMultiplyAdd<Lanes> {
  static Lanes apply(const Lanes& a, const Lanes& b, const Lanes& c) {
    return Lanes(_mm512_fmadd_pd(static_cast<__m512d>(a), static_cast<__m512d>(b), static_cast<__m512d>(c)));
  }
};
#endif

// Lane i holds f(i), i = 0 .. kLanes - 1 (the loads unroll: i is a constant in each).
template <class F>
Lanes lanes_of(F&& f) {
  return Lanes([&](auto i) { return static_cast<double>(f(static_cast<int>(i))); });
}

// Records of a block picked by index (the two spheres of each link), in an array of records of
// Stride doubles: lane i is the record at base + index[i] * Stride, its field c the double c of
// the record. The records are read as their object representation: every member read must be a
// double at a fixed place. (The interactions' own data is blocked, solver/interaction_list.hpp,
// and read with plain vector loads.)
template <std::size_t N>
using Columns = std::array<Lanes, N>;

// columns[c] lane i = field c of record index[i]. AVX-512: one gather instruction a field (on
// this project's machines cheaper than loading the records whole and transposing them).
template <std::size_t N, std::size_t Stride>
Columns<N> load_columns(const double* base, const std::uint32_t* index) {
  static_assert(N <= Stride);
  Columns<N> out;
#ifdef CDEM_AVX512_LANES
  __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index));
  if constexpr (Stride > 1) i = _mm256_mullo_epi32(i, _mm256_set1_epi32(static_cast<int>(Stride)));
  for (std::size_t c = 0; c < N; ++c) out[c] = Lanes(_mm512_i32gather_pd(i, base + c, sizeof(double)));
#else
  for (std::size_t c = 0; c < N; ++c)
    out[c] = lanes_of([&](int i) {
      double v;
      std::memcpy(&v, reinterpret_cast<const char*>(base) + (index[i] * Stride + c) * sizeof(double), sizeof v);
      return v;
    });
#endif
  return out;
}

inline Vec3Lanes vec3_of(const Columns<3>& c) { return {c[0], c[1], c[2]}; }

}  // namespace cdem
