// The packing reader (io/packing_csv.cpp: `shape: packing` files) on any bytes.
#include "fuzz_support.hpp"
#include "io/packing_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cdem::fuzz::scratch().write("packing.csv", cdem::fuzz::bytes_of(data, size));
  cdem::fuzz::expect_reader_errors([&] { cdem::read_packing_csv(path); });
  return 0;
}
