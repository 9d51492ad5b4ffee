// Giving the allocator's free memory back to the system between the stages of a run.
#pragma once

namespace cdem {

// After a stage that allocated and freed much (the packing, the assembly), glibc keeps the freed
// pages resident for reuse, which the next stage's differently sized arrays do not always reuse:
// a 1M-DE bench then peaked 50-70 MB higher than its own arrays. malloc_trim gives them back.
// Does nothing where the C library has no malloc_trim.
void return_free_memory();

}  // namespace cdem
