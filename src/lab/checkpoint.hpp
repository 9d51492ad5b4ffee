// Checkpoints (docs/design.md `checkpoint.*`): the resumable state of a long run, so that a resumed run
// ends with bitwise the curve of an uninterrupted one. One file holds the Simulation's snapshot and
// the lab's own state as an opaque string; it is bound to its case by the caller's fingerprint.
//
// Layout (little-endian): "CDEMCKPT", format version (u32), fingerprint (u64), lab state (string),
// the snapshot field by field, then an FNV-1a checksum (u64) of every byte before it.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "solver/simulation.hpp"

namespace cdem {

// Writes the snapshot of `sim` and `lab_state` atomically (write_file_atomically: a crash leaves
// the previous checkpoint in place). On several ranks every rank calls it and the first writes the
// whole specimen, which any rank count can resume. `fingerprint` identifies the case and the specimen, so that a
// checkpoint is never resumed against another case. Throws RunError when the file cannot be written.
void write_checkpoint(const std::string& path, Simulation& sim, const std::string& lab_state,
                      std::uint64_t fingerprint);

struct CheckpointContents {
  std::string lab_state;
};

// Restores into `sim`, built from the same case as the simulation that wrote the file. Throws
// InputError naming the path and saying what to do for a missing file, a file that is no
// checkpoint or of another format version, another fingerprint, another particle or link count,
// and a truncated or corrupt file; `sim` is untouched then.
CheckpointContents read_checkpoint(const std::string& path, Simulation& sim, std::uint64_t fingerprint);

// FNV-1a 64-bit hash of a byte string (to fingerprint the case text); `so_far`: the hash of the
// bytes before these, to hash a stream piece by piece.
constexpr std::uint64_t kFingerprintBasis = 14695981039346656037ull;
std::uint64_t fingerprint_of(std::string_view bytes, std::uint64_t so_far = kFingerprintBasis);

}  // namespace cdem
