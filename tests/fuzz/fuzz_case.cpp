// The case reader (io/case_loader.cpp, io/yaml_schema.cpp, io/material_section.cpp) on any bytes.
// A `file:` key is only checked for existence, never opened, so the harness reads no other file.
#include "fuzz_support.hpp"
#include "input/case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = cdem::fuzz::bytes_of(data, size);
  const std::string path = cdem::fuzz::scratch().write("case.yaml", text);
  cdem::fuzz::expect_reader_errors([&] { cdem::load_case(path, cdem::fuzz::overrides_in(text)); });
  return 0;
}
