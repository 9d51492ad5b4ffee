// The checkpoint reader (lab/checkpoint.cpp, io/binary_archive.cpp, Simulation::restore) on any
// bytes, into a small simulation built here. Each input is read twice: as it is, and with its
// fingerprint taken as the case's and its checksum made right, so that mutations get past the
// checksum to the field lengths, the enumerations and the restore checks. A checkpoint that is
// accepted is stepped on: restore() promises the step every array at the length it assumes.
//
// With CDEM_FUZZ_WRITE_SEED=<file> the harness writes a valid checkpoint of its simulation there
// and exits: the seed of the corpus (scripts/fuzz.sh), in step with the current format.
#include <cstring>

#include "core/floating_point.hpp"
#include "fuzz_support.hpp"
#include "lab/checkpoint.hpp"
#include "laws/cohesive_mtl_model.hpp"

namespace {

constexpr std::uint64_t kFingerprint = 0x6364656d2d66757aull;

// Eight spheres at the corners of a cube, linked along its edges, the two x faces in two velocity
// groups closing in: a few steps break nothing but exercise every array of the state.
cdem::Simulation small_simulation() {
  const cdem::Material material;
  const double r = 0.005, d = 0.0102;
  cdem::Particles p;
  for (int i = 0; i < 8; ++i)
    p.add({d * (i & 1), d * ((i >> 1) & 1), d * ((i >> 2) & 1)}, r, 2500, static_cast<std::uint8_t>(1 + (i & 1)));
  cdem::InteractionList links;
  cdem::InteractionHistory intact;
  intact.state = cdem::InteractionState::intact;
  for (std::uint32_t a = 0; a < 8; ++a)
    for (std::uint32_t bit : {1u, 2u, 4u})
      if ((a & bit) == 0) links.add<cdem::CohesiveMtlModel>(a, a | bit, {d}, intact);
  cdem::VelocityGroup low, high;
  low.velocity = {0.5, 0, 0};
  high.velocity = {-0.5, 0, 0};
  cdem::Simulation sim(std::move(p), std::move(links), material, {}, {low, high});
  sim.run(3);
  return sim;
}

struct Fixture {
  Fixture() : sim(small_simulation()), pristine(sim.snapshot()) {}
  cdem::Simulation sim;
  cdem::SimulationSnapshot pristine;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void read_into_fixture(const std::string& path, std::uint64_t fingerprint) {
  Fixture& f = fixture();
  cdem::fuzz::expect_reader_errors([&] {
    cdem::read_checkpoint(path, f.sim, fingerprint);
    f.sim.run(2);
  });
  f.sim.restore(f.pristine);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  cdem::flush_subnormals_to_zero();
  if (const char* seed = std::getenv("CDEM_FUZZ_WRITE_SEED")) {
    cdem::write_checkpoint(seed, fixture().sim, "{\"test\": \"compression\", \"peak\": 1.5e7}", kFingerprint);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(cdem::fuzz::bytes_of(data, size));
  read_into_fixture(cdem::fuzz::scratch().write("checkpoint.bin", bytes), kFingerprint);

  // The layout's offsets (lab/checkpoint.hpp): magic 8, version 4, fingerprint 8, ..., checksum 8.
  constexpr std::size_t kFingerprintAt = 12, kHeader = 20, kChecksum = 8;
  if (bytes.size() < kHeader + kChecksum) return 0;
  std::uint64_t written_for = 0;
  std::memcpy(&written_for, bytes.data() + kFingerprintAt, sizeof written_for);
  const std::size_t covered = bytes.size() - kChecksum;
  const std::uint64_t sum = cdem::fingerprint_of(std::string_view(bytes).substr(0, covered));
  std::memcpy(bytes.data() + covered, &sum, sizeof sum);
  read_into_fixture(cdem::fuzz::scratch().write("checkpoint.bin", bytes), written_for);
  return 0;
}
