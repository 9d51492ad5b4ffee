// Checkpoints: a run resumed from one ends bitwise where the uninterrupted run ends, and a file
// that cannot belong to the case is refused with a message naming it and saying what to do.
#include "lab/checkpoint.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "core/floating_point.hpp"
#include "io/yaml_test_files.hpp"
#include "support/crushed_prism.hpp"
#include "support/same_state.hpp"

namespace cdem {
namespace {

using test::input_error;
using test::TempDir;

const std::uint64_t kFingerprint = fingerprint_of("specimen: {shape: box}\n");

// As in the snapshot test: at the checkpoint the first contacts are live, after it links break
// and contacts form.
constexpr std::uint64_t kBefore = 3000, kAfter = 1000;

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void overwrite(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

struct Resumption {
  SimulationSnapshot uninterrupted, at_checkpoint, resumed;
};

// Run A goes kBefore + kAfter steps at once; run B stops after kBefore steps, writes a checkpoint,
// and a fresh simulation built from the same inputs reads it and goes the remaining kAfter steps.
Resumption interrupt_and_resume(double ramp, const std::string& path) {
  flush_subnormals_to_zero();
  Simulation whole = testing::crushed_prism();
  whole.set_velocity_ramp(ramp);
  whole.run(kBefore + kAfter);

  Simulation before = testing::crushed_prism();
  before.set_velocity_ramp(ramp);
  before.run(kBefore);
  write_checkpoint(path, before, "{}", kFingerprint);

  Simulation after = testing::crushed_prism();  // at ramp 1 until the checkpoint says otherwise
  read_checkpoint(path, after, kFingerprint);
  after.run(kAfter);
  return {whole.snapshot(), before.snapshot(), after.snapshot()};
}

TEST(Checkpoint, ResumedRunEndsBitwiseWhereTheUninterruptedRunEnds) {
  TempDir dir;
  const Resumption r = interrupt_and_resume(1.0, (dir.path() / "checkpoint.bin").string());
  const SimulationSnapshot &a = r.uninterrupted, &b = r.resumed, &mid = r.at_checkpoint;
  ASSERT_GT(a.failures.tensile + a.failures.shear, mid.failures.tensile + mid.failures.shear)
      << "links must break after the checkpoint";
  ASSERT_GT(a.contacts_created, mid.contacts_created) << "contacts must form after the checkpoint";
  EXPECT_TRUE(testing::same_bits(a.particles.position, b.particles.position));
  EXPECT_TRUE(testing::same_bits(a.particles.velocity, b.particles.velocity));
  EXPECT_TRUE(testing::same_bits(a.particles.angular_velocity, b.particles.angular_velocity));
  EXPECT_TRUE(testing::same_bits(a.particles.rotation, b.particles.rotation));
  EXPECT_TRUE(testing::same_bits(a.links.history_values, b.links.history_values));
  EXPECT_TRUE(testing::same_bits(a.links.history_flags, b.links.history_flags));
  EXPECT_TRUE(testing::same_bits(a.time, b.time));
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.failures.tensile, b.failures.tensile);
  EXPECT_EQ(a.failures.shear, b.failures.shear);
  EXPECT_EQ(a.contacts_created, b.contacts_created);
  EXPECT_EQ(testing::state_difference(a, b), "");  // and everything else
}

TEST(Checkpoint, ResumedRunKeepsAFractionalVelocityRamp) {
  TempDir dir;
  const Resumption r = interrupt_and_resume(0.37, (dir.path() / "checkpoint.bin").string());
  EXPECT_EQ(r.resumed.ramp, 0.37);
  EXPECT_GT(r.resumed.failures.tensile + r.resumed.failures.shear,
            r.at_checkpoint.failures.tensile + r.at_checkpoint.failures.shear);
  EXPECT_EQ(testing::state_difference(r.uninterrupted, r.resumed), "");
}

// A checkpoint of a short run, for the tests of what is refused.
class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    Simulation sim = testing::crushed_prism();
    sim.run(10);
    write_checkpoint(path, sim, "{}", kFingerprint);
  }
  // The message of the InputError that reading the file into `sim` throws; `sim` must not change.
  std::string refusal(Simulation& sim, std::uint64_t fingerprint = kFingerprint) const {
    const SimulationSnapshot before = sim.snapshot();
    const std::string message = input_error([&] { read_checkpoint(path, sim, fingerprint); });
    EXPECT_EQ(testing::state_difference(sim.snapshot(), before, true), "") << "a refused checkpoint changed the state";
    return message;
  }
  std::string refusal() const {
    Simulation sim = testing::crushed_prism();
    return refusal(sim);
  }

  TempDir dir;
  const std::string path = (dir.path() / "checkpoint.bin").string();
};

TEST_F(CheckpointFile, RestoresEveryFieldAndTheLabState) {
  Simulation sim = testing::crushed_prism();
  sim.set_fixed_time_step(0.5 * sim.critical_time_step());
  sim.set_velocity_ramp(0.25);
  sim.groups()[1].fix_rotation = true;
  sim.run(20);  // 20 steps since the last time-step refresh
  using namespace std::string_literals;
  const std::string lab_state = "{\"test\": \"compression\", \"peak\": 6.7e7}\n\0 and \xc3\xa9"s;
  write_checkpoint(path, sim, lab_state, kFingerprint);
  Simulation fresh = testing::crushed_prism();
  const CheckpointContents contents = read_checkpoint(path, fresh, kFingerprint);
  EXPECT_EQ(contents.lab_state, lab_state);
  EXPECT_EQ(testing::state_difference(fresh.snapshot(), sim.snapshot(), true), "");
}

TEST_F(CheckpointFile, LabStateOfAnyBytesRoundTrips) {
  Simulation sim = testing::crushed_prism();
  using namespace std::string_literals;
  for (const std::string& lab_state : {""s, "{\"a\":[1,2]}\0\xff"s, std::string(100000, 'x')}) {
    write_checkpoint(path, sim, lab_state, kFingerprint);
    EXPECT_EQ(read_checkpoint(path, sim, kFingerprint).lab_state, lab_state);
  }
}

TEST_F(CheckpointFile, IsWrittenAtomicallyOverThePreviousOne) {
  Simulation sim = testing::crushed_prism();
  sim.run(5);
  write_checkpoint(path, sim, "second", kFingerprint);
  std::vector<std::filesystem::path> entries(std::filesystem::directory_iterator(dir.path()), {});
  ASSERT_EQ(entries.size(), 1u) << "a temporary file was left behind";
  EXPECT_EQ(entries[0].string(), path);
  Simulation fresh = testing::crushed_prism();
  EXPECT_EQ(read_checkpoint(path, fresh, kFingerprint).lab_state, "second");
  EXPECT_EQ(fresh.steps(), 5u);
}

TEST_F(CheckpointFile, RefusesAnotherFingerprint) {
  Simulation sim = testing::crushed_prism();
  const std::string message = refusal(sim, kFingerprint + 1);
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "another case (fingerprint mismatch)");
  EXPECT_CONTAINS(message, "rerun without --resume or delete it");
}

TEST_F(CheckpointFile, RefusesATruncatedFile) {
  const std::string bytes = bytes_of(path);
  overwrite(path, bytes.substr(0, bytes.size() / 2));
  const std::string message = refusal();
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "truncated or corrupt");
  overwrite(path, bytes.substr(0, 10));  // cut inside the header
  EXPECT_CONTAINS(refusal(), "truncated or corrupt");
}

TEST_F(CheckpointFile, RefusesACorruptByte) {
  std::string bytes = bytes_of(path);
  bytes[bytes.size() / 2] ^= 0x10;
  overwrite(path, bytes);
  const std::string message = refusal();
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "checksum mismatch");
}

TEST_F(CheckpointFile, RefusesBadMagicAndAnotherFormatVersion) {
  const std::string bytes = bytes_of(path);
  overwrite(path, "CDEMCKPX" + bytes.substr(8));
  std::string message = refusal();
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "not a cdem checkpoint (bad magic)");
  std::string other_version = bytes;
  other_version[8] = 99;  // the version follows the magic
  overwrite(path, other_version);
  message = refusal();
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "format version 99");
}

// A length must fit the bytes left at its elements' size in the file (24 bytes a Vec3), not at one
// byte each: a corrupt length in a large checkpoint would otherwise
// allocate hundreds of times the file's size before the read ran out of bytes.
TEST_F(CheckpointFile, RefusesALengthTheBytesLeftCannotHoldAtItsElementSize) {
  std::string bytes = bytes_of(path);
  // The count of particles.position: after the magic, the version, the fingerprint, the lab
  // state "{}" and the model's name, each string with its length.
  const std::size_t at = 8 + 4 + 8 + 8 + 2 + 8 + std::string("cohesive_mtl").size();
  const std::uint64_t count = (bytes.size() - at - 8) / 2;  // fits at 1 byte an element, not at 24
  std::memcpy(bytes.data() + at, &count, sizeof count);
  const std::uint64_t sum = fingerprint_of(std::string_view(bytes).substr(0, bytes.size() - 8));
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, sizeof sum);
  overwrite(path, bytes);
  const std::string message = refusal();
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, fmt::format("a length of {} at offset", count));  // offsets count from the lab state
  EXPECT_CONTAINS(message, "bytes left");
}

TEST_F(CheckpointFile, RefusesAMissingFile) {
  std::filesystem::remove(path);
  const std::string message = refusal();
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "rerun without --resume");
}

TEST_F(CheckpointFile, RefusesAnotherParticleOrLinkCount) {
  Simulation fewer_particles = testing::crushed_prism({}, 3);
  std::string message = refusal(fewer_particles);
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "written for another specimen");
  Simulation fewer_links = testing::crushed_prism({}, 4, 7);
  ASSERT_EQ(fewer_links.particles().size(), testing::crushed_prism().particles().size());
  ASSERT_NE(fewer_links.links().size(), testing::crushed_prism().links().size());
  message = refusal(fewer_links);
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "links");
}

// The checkpoint writer borrows the state rather than copying it: what it sees is the snapshot, and
// the simulation is whole again afterwards, also when the writer throws (a full disk).
TEST(Checkpoint, ALentSnapshotIsTheSnapshotAndTheStateComesBack) {
  Simulation sim = testing::crushed_prism();
  sim.run(500);
  const SimulationSnapshot before = sim.snapshot();
  bool seen = false;
  sim.lend_snapshot([&](const SimulationSnapshot& s) {
    seen = true;
    EXPECT_EQ(testing::state_difference(before, s), "");
  });
  EXPECT_TRUE(seen);
  EXPECT_EQ(testing::state_difference(before, sim.snapshot()), "");
  EXPECT_THROW(sim.lend_snapshot([](const SimulationSnapshot&) { throw RunError("disk full"); }), RunError);
  EXPECT_EQ(testing::state_difference(before, sim.snapshot()), "");
  EXPECT_GT(before.links.size(), 0u);
}

TEST(Checkpoint, FingerprintIsFnv1a64) {
  EXPECT_EQ(fingerprint_of(""), 0xcbf29ce484222325ull);  // the offset basis
  EXPECT_EQ(fingerprint_of("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fingerprint_of("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(fingerprint_of("bar", fingerprint_of("foo")), 0x85944171f73967e8ull);  // piece by piece
}

// A file edited by hand and its checksum recomputed passes every format check: the particles must
// still be where a test of this specimen can have taken them.
TEST(Checkpoint, AParticleMovedOutOfReachIsRefusedAlthoughTheChecksumHolds) {
  TempDir dir;
  const std::string path = (dir.path() / "moved.bin").string();
  Simulation sim = testing::crushed_prism();
  sim.run(10);
  write_checkpoint(path, sim, "{}", kFingerprint);
  Simulation fresh = testing::crushed_prism();
  EXPECT_NO_THROW(read_checkpoint(path, fresh, kFingerprint));

  sim.particles().position[7].x += 4.0;  // 4 m: far outside a prism of a few centimetres
  write_checkpoint(path, sim, "{}", kFingerprint);
  Simulation other = testing::crushed_prism();
  const SimulationSnapshot before = other.snapshot();
  const std::string message = input_error([&] { read_checkpoint(path, other, kFingerprint); });
  EXPECT_CONTAINS(message, path + ": particle 7 is at (");
  EXPECT_CONTAINS(message, "out of reach for this specimen");
  EXPECT_CONTAINS(message, "rerun without --resume");
  EXPECT_EQ(other.snapshot().particles.position, before.particles.position);  // untouched

  sim.particles().position[7].x = std::nan("");
  write_checkpoint(path, sim, "{}", kFingerprint);
  EXPECT_CONTAINS(input_error([&] { read_checkpoint(path, other, kFingerprint); }), "not finite for this specimen");
}

}  // namespace
}  // namespace cdem
