// Subnormal numbers (below 2.2e-308) carry no physics here but cost up to a hundred cycles per
// operation on x86: a specimen at rest, or the far field of a slow test, is full of them.
#pragma once

namespace cdem {

// Flush subnormal results and inputs to zero in the calling thread and in every OpenMP thread.
void flush_subnormals_to_zero();

}  // namespace cdem
