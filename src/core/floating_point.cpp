#include "core/floating_point.hpp"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace cdem {

void flush_subnormals_to_zero() {
#if defined(__SSE__)
  constexpr unsigned flush_to_zero = 0x8000, denormals_are_zero = 0x0040;  // MXCSR bits FTZ, DAZ
  _mm_setcsr(_mm_getcsr() | flush_to_zero | denormals_are_zero);
#pragma omp parallel
  _mm_setcsr(_mm_getcsr() | flush_to_zero | denormals_are_zero);
#endif
}

}  // namespace cdem
