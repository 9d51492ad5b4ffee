// How the process asks the C library for memory.
#pragma once

namespace cdem {

// Arrays of 4 MiB or more get pages of their own from the system, given back when freed. glibc
// otherwise raises that threshold to the size of each such array freed (up to 32 MiB), so that
// later arrays of a few MB land in its heap, whose freed pages stay resident: the 1M-DE bench of
// 1 000 steps peaked at 1 012-1 024 bytes a DE that way, 925-948 with the fixed threshold
// (docs/performance.md). Does nothing where the C library is not glibc. Call it after MPI has
// started (the same call before MPI_Init gave 1 014 bytes a DE).
void fix_allocator_thresholds();

}  // namespace cdem
