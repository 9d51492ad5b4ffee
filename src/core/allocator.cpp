#include "core/allocator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace cdem {

void fix_allocator_thresholds() {
#if defined(__GLIBC__)
  ::mallopt(M_MMAP_THRESHOLD, 4 << 20);  // a fixed value also stops glibc's own adjustment of it
#endif
}

}  // namespace cdem
