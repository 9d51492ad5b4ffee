// The binary archive of checkpoints: what is written reads back, in little-endian bytes, and any
// read past the end (a truncated file, a corrupt length) is an InputError naming the file.
#include "io/binary_archive.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::input_error;

TEST(CheckpointArchive, RoundTripsNumbersStringsAndVectors) {
  BinaryWriter w;
  w.put_bytes("MAGC");
  w.put(std::uint64_t{1} << 63);
  w.put(-0.0);
  w.put(true);
  w.put_string(std::string("a\0b", 3));
  w.put_vector(std::vector<double>{1.5, -2.25});
  w.put_vector(std::vector<std::uint8_t>{});
  BinaryReader r(w.bytes(), "x.bin");
  EXPECT_EQ(r.get_bytes(4), "MAGC");
  EXPECT_EQ(r.get<std::uint64_t>(), std::uint64_t{1} << 63);
  EXPECT_TRUE(std::signbit(r.get<double>()));
  EXPECT_TRUE(r.get<bool>());
  EXPECT_EQ(r.get_string(), std::string("a\0b", 3));
  EXPECT_EQ(r.get_vector<double>(), (std::vector<double>{1.5, -2.25}));
  EXPECT_TRUE(r.get_vector<std::uint8_t>().empty());
  EXPECT_EQ(r.remaining(), 0u);
  r.expect_end();
}

// A writer with a sink hands it the same bytes as a writer that keeps them, in pieces (a large
// array as one), and keeps none of them once flushed.
TEST(CheckpointArchive, AStreamedArchiveHasTheSameBytes) {
  const std::vector<double> large(300000, 0.125);  // 2.4 MB: past the piece size
  auto write = [&](BinaryWriter& w) {
    w.put_bytes("MAGC");
    w.put(std::uint32_t{7});
    w.put_vector(large);
    for (int k = 0; k < 200000; ++k) w.put(static_cast<double>(k));  // many small puts: 1.6 MB
    w.put_string("end");
  };
  BinaryWriter kept;
  write(kept);
  std::string streamed;
  std::size_t pieces = 0, largest = 0;
  BinaryWriter w([&](std::string_view piece) {
    streamed.append(piece);
    ++pieces;
    largest = std::max(largest, piece.size());
  });
  write(w);
  w.flush();
  EXPECT_TRUE(w.bytes().empty());
  EXPECT_EQ(streamed, kept.bytes());
  EXPECT_GE(pieces, 3u);
  EXPECT_EQ(largest, large.size() * sizeof(double));
}

TEST(CheckpointArchive, WritesLittleEndianWithEightByteLengths) {
  BinaryWriter w;
  w.put(std::uint32_t{0x01020304});
  w.put_string("z");
  EXPECT_EQ(w.bytes(), std::string("\x04\x03\x02\x01\x01\0\0\0\0\0\0\0z", 13));
}

TEST(CheckpointArchive, ReadingPastTheEndIsAnInputErrorNamingThePath) {
  BinaryWriter w;
  w.put(std::uint16_t{7});
  BinaryReader r(w.bytes(), "/tmp/run/checkpoint.bin", "checkpoint", "delete it");
  const std::string message = input_error([&] { r.get<std::uint32_t>(); });
  EXPECT_CONTAINS(message, "/tmp/run/checkpoint.bin: checkpoint is truncated or corrupt");
  EXPECT_CONTAINS(message, ": delete it");
}

TEST(CheckpointArchive, RefusesCorruptLengthsFlagsAndTrailingBytes) {
  BinaryWriter w;
  w.put(std::uint64_t{1} << 40);  // a length far beyond the file
  w.put(std::uint8_t{2});
  EXPECT_CONTAINS(input_error([&] { BinaryReader(w.bytes(), "a.bin").get_vector<double>(); }), "a.bin");
  EXPECT_CONTAINS(input_error([&] { BinaryReader(w.bytes(), "a.bin").get_string(); }), "a.bin");
  BinaryReader flag(std::string_view(w.bytes()).substr(8), "a.bin");
  EXPECT_CONTAINS(input_error([&] { flag.get<bool>(); }), "neither 0 nor 1");
  BinaryReader trailing(w.bytes(), "a.bin");
  trailing.get<std::uint64_t>();
  EXPECT_CONTAINS(input_error([&] { trailing.expect_end(); }), "1 unexpected bytes");
}

}  // namespace
}  // namespace cdem
