// The law reader (io/law_loader.cpp: the path with its nested repeat blocks) on any bytes.
#include "fuzz_support.hpp"
#include "input/case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = cdem::fuzz::bytes_of(data, size);
  const std::string path = cdem::fuzz::scratch().write("law.yaml", text);
  cdem::fuzz::expect_reader_errors([&] { cdem::load_law_case(path, cdem::fuzz::overrides_in(text)); });
  return 0;
}
