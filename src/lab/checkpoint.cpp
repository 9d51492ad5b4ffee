#include "lab/checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <filesystem>
#include <fstream>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/binary_archive.hpp"

namespace cdem {
namespace {

constexpr std::string_view kMagic = "CDEMCKPT";
constexpr std::uint32_t kVersion = 9;  // bump on any change of what the field lists below write
constexpr const char* kAdvice = "rerun without --resume or delete it";
constexpr const char* kWhat = "checkpoint";

template <class T, class U>
concept Is = std::same_as<std::remove_const_t<T>, U>;

template <class T>
struct IsVectorOf : std::false_type {};
template <class T>
struct IsVectorOf<std::vector<T>> : std::true_type {};
template <class T>
concept Vector = IsVectorOf<std::remove_const_t<T>>::value;
template <class T>
concept ScalarVector = Vector<T> && ArchiveScalar<typename T::value_type>;

// ---- The fields of each record, listed once for both writing and reading, so the two orders
// cannot differ. Each list is a structured binding, which stops compiling when a member is added
// to the struct: a new field cannot be forgotten here (bump kVersion when adding it).

template <class Ar, Is<Vec3> T>
void fields(Ar& ar, T& v) {
  auto& [x, y, z] = v;
  ar(x, y, z);
}

template <class Ar, Is<Particles> T>
void fields(Ar& ar, T& p) {
  auto& [position, initial_position, velocity, angular_velocity, rotation, force, torque, radius, group, density,
         rotational_inertia_scale] = p;
  ar(position, initial_position, velocity, angular_velocity, rotation, force, torque, radius, group, density,
     rotational_inertia_scale);
}

template <class Ar, Is<InteractionLayout> T>
void fields(Ar& ar, T& l) {
  auto& [constants, values, flags] = l;
  ar(constants, values, flags);
}

template <class Ar, Is<InteractionList> T>
void fields(Ar& ar, T& list) {
  // The model's records as rows (whose flags Simulation::restore checks against the model).
  auto& [layout, a, b, constant_blocks, history_values, history_flags] = list;
  ar(layout, a, b, constant_blocks, history_values, history_flags);
}

template <class Ar, Is<VelocityGroup> T>
void fields(Ar& ar, T& g) {
  auto& [velocity, prescribe, fix_rotation] = g;
  ar(velocity, prescribe, fix_rotation);
}

template <class Ar, Is<FailureCounts> T>
void fields(Ar& ar, T& f) {
  auto& [tensile, shear] = f;
  ar(tensile, shear);
}

template <class Ar, Is<PhaseTimes> T>
void fields(Ar& ar, T& t) {
  auto& [detection, laws, gather, integration, communication] = t;
  ar(detection, laws, gather, integration, communication);
}

template <class Ar, Is<SimulationSnapshot> T>
void fields(Ar& ar, T& s) {
  auto& [model, particles, links, candidates, position_at_build, groups, ramp, dt, dt_critical, dt_fixed, dt_previous,
         time, steps, steps_since_refresh, contacts_created, failures, times] = s;
  ar(model, particles, links, candidates, position_at_build, groups, ramp, dt, dt_critical, dt_fixed, dt_previous, time,
     steps, steps_since_refresh, contacts_created, failures, times);
}

// ---- Walking the field lists. Arrays of numbers go as one block, anything else element by
// element, so no padding byte ever reaches the file (two checkpoints of one state are equal).

class Save {
 public:
  explicit Save(BinaryWriter& w) : w_(w) {}
  template <class... T>
  void operator()(const T&... x) {
    (one(x), ...);
  }

 private:
  template <class T>
  void one(const T& x) {
    if constexpr (ArchiveScalar<T>) {
      w_.put(x);
    } else if constexpr (std::is_same_v<T, std::string>) {
      w_.put_string(x);
    } else if constexpr (std::is_enum_v<T>) {
      w_.put(static_cast<std::underlying_type_t<T>>(x));
    } else if constexpr (std::is_array_v<T>) {
      for (const auto& e : x) one(e);
    } else if constexpr (ScalarVector<T>) {
      w_.put_vector(x);
    } else if constexpr (Vector<T>) {
      w_.put<std::uint64_t>(x.size());
      for (const auto& e : x) one(e);
    } else {
      fields(*this, x);
    }
  }
  BinaryWriter& w_;
};

// The fewest bytes an element of T takes in the file: a default T's (a vector in it is one length).
template <class T>
std::size_t min_archived_bytes() {
  static const std::size_t n = [] {
    BinaryWriter w;
    Save{w}(T{});
    return w.bytes().size();
  }();
  return n;
}

class Load {
 public:
  explicit Load(BinaryReader& r) : r_(r) {}
  template <class... T>
  void operator()(T&... x) {
    (one(x), ...);
  }

 private:
  template <class T>
  void one(T& x) {
    if constexpr (ArchiveScalar<T>) {
      x = r_.get<T>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      x = r_.get_string();
    } else if constexpr (std::is_array_v<T>) {
      for (auto& e : x) one(e);
    } else if constexpr (ScalarVector<T>) {
      x = r_.get_vector<typename T::value_type>();
    } else if constexpr (Vector<T>) {
      // Bounded by the bytes left at this element size: a corrupt length must not allocate up to
      // sizeof(T) for each byte of the file.
      x.resize(r_.get_count(min_archived_bytes<typename T::value_type>()));
      for (auto& e : x) one(e);
    } else {
      fields(*this, x);
    }
  }
  BinaryReader& r_;
};

void map_checkpoint(const std::string& path, MappedFile& file) {
  if (const std::string why = file.open(path); !why.empty())
    throw InputError(fmt::format("{}: cannot read the checkpoint ({}): rerun without --resume", path, why));
}

// A checkpoint that passed its checksum may still have been edited (and its checksum recomputed):
// its particles must sit where a test of this specimen can have taken them. Within a strain of 1,
// no DE leaves the specimen's bounding box grown by its own diagonal; every number is finite.
void check_plausible(const std::string& path, const Particles& saved, const Particles& built) {
  Vec3 lo = built.initial_position.empty() ? Vec3{} : built.initial_position.front(), hi = lo;
  for (const Vec3& x : built.initial_position) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  const double reach = norm(hi - lo);
  if (saved.velocity.size() != saved.size() || saved.angular_velocity.size() != saved.size()) return;  // restore() refuses
  for (std::size_t i = 0; i < saved.size(); ++i) {
    const Vec3& x = saved.position[i];
    const bool finite = std::isfinite(norm(x)) && std::isfinite(norm(saved.velocity[i])) &&
                        std::isfinite(norm(saved.angular_velocity[i]));
    const bool inside = x.x >= lo.x - reach && x.x <= hi.x + reach && x.y >= lo.y - reach && x.y <= hi.y + reach &&
                        x.z >= lo.z - reach && x.z <= hi.z + reach;
    if (!finite || !inside)
      throw InputError(fmt::format("{}: particle {} is at ({:.4g}, {:.4g}, {:.4g}) m with velocity ({:.4g}, {:.4g}, "
                                   "{:.4g}) m/s, {} for this specimen (box ({:.4g}, {:.4g}, {:.4g}) to ({:.4g}, {:.4g}, "
                                   "{:.4g}) m): the checkpoint is corrupt; {}",
                                   path, i, x.x, x.y, x.z, saved.velocity[i].x, saved.velocity[i].y,
                                   saved.velocity[i].z, finite ? "out of reach" : "not finite", lo.x, lo.y, lo.z, hi.x,
                                   hi.y, hi.z, kAdvice));
  }
}

void write_snapshot_file(const std::string& path, const SimulationSnapshot& snapshot, const std::string& lab_state,
                         std::uint64_t fingerprint) {
  // Streamed to the file with its checksum, so that the file is never whole in memory as well.
  AtomicFileWriter file(path);
  std::uint64_t checksum = kFingerprintBasis;
  BinaryWriter w([&](std::string_view piece) {
    checksum = fingerprint_of(piece, checksum);
    file.append(piece);
  });
  w.put_bytes(kMagic);
  w.put(kVersion);
  w.put(fingerprint);
  w.put_string(lab_state);
  Save{w}(snapshot);
  w.flush();
  BinaryWriter end;
  end.put(checksum);
  file.append(end.bytes());
  file.commit();
}

}  // namespace

void write_checkpoint(const std::string& path, Simulation& sim, const std::string& lab_state,
                      std::uint64_t fingerprint) {
  sim.lend_snapshot([&](const SimulationSnapshot& snapshot) {  // collective on several ranks: the first one writes
    if (sim.domain().rank() == 0) write_snapshot_file(path, snapshot, lab_state, fingerprint);
  });
}

namespace {

// The checked contents of a checkpoint file; the file is unmapped when this returns, before the
// simulation takes the snapshot apart.
CheckpointContents parse_checkpoint(const std::string& path, std::uint64_t fingerprint, SimulationSnapshot& s) {
  MappedFile file;  // every rank reads it: mapped, the ranks of a machine share its pages
  map_checkpoint(path, file);
  const std::string_view bytes = file.bytes();
  BinaryReader header(bytes, path, kWhat, kAdvice);
  if (header.get_bytes(kMagic.size()) != kMagic)
    throw InputError(fmt::format("{}: not a cdem checkpoint (bad magic): {}", path, kAdvice));
  if (const auto version = header.get<std::uint32_t>(); version != kVersion)
    throw InputError(fmt::format("{}: checkpoint of format version {}, this cdem reads version {}: {}", path, version,
                                 kVersion, kAdvice));
  const auto written_for = header.get<std::uint64_t>();

  // Nothing after the header is believed before the checksum says the file is whole.
  constexpr std::size_t kChecksumBytes = sizeof(std::uint64_t);
  if (header.remaining() < kChecksumBytes) header.fail("no checksum");
  const std::string_view covered = std::string_view(bytes).substr(0, bytes.size() - kChecksumBytes);
  BinaryReader checksum(std::string_view(bytes).substr(covered.size()), path, kWhat, kAdvice);
  if (checksum.get<std::uint64_t>() != fingerprint_of(covered)) header.fail("checksum mismatch");
  if (written_for != fingerprint)
    throw InputError(fmt::format("{}: was written for another case (fingerprint mismatch): {}", path, kAdvice));

  BinaryReader body(covered.substr(header.offset()), path, kWhat, kAdvice);
  CheckpointContents contents{body.get_string()};
  Load{body}(s);
  body.expect_end();
  return contents;
}

}  // namespace

CheckpointContents read_checkpoint(const std::string& path, Simulation& sim, std::uint64_t fingerprint) {
  SimulationSnapshot s;
  CheckpointContents contents = parse_checkpoint(path, fingerprint, s);
  const std::size_t links = sim.link_count();  // of the whole specimen (collective on several ranks)
  if (s.particles.size() != sim.particles().size() || s.links.size() != links)
    throw InputError(fmt::format("{}: the checkpoint holds {} particles and {} links, the case gives {} and {}: it was "
                                 "written for another specimen; {}",
                                 path, s.particles.size(), s.links.size(), sim.particles().size(), links, kAdvice));
  check_plausible(path, s.particles, sim.particles());
  try {
    sim.restore(std::move(s));
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}: {}", path, e.what(), kAdvice));
  }
  return contents;
}

// FNV-1a, 64-bit offset basis and prime from http://www.isthe.com/chongo/tech/comp/fnv/ (Fowler, Noll, Vo).
std::uint64_t fingerprint_of(std::string_view bytes, std::uint64_t h) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace cdem
