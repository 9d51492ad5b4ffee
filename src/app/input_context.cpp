#include "app/input_context.hpp"

#include <string_view>

#include <fmt/format.h>

#include "input/yaml_schema.hpp"

namespace cdem {
namespace {

// The key path a message starts with ("specimen.coordination" of "specimen.coordination = 12: ..."),
// or "" when it starts otherwise. Its first word must be a section of the case file.
std::string leading_key(const std::string& message) {
  const auto end = message.find_first_not_of("abcdefghijklmnopqrstuvwxyz_.");
  if (end == std::string::npos || end == 0 || (message[end] != ' ' && message[end] != ':')) return "";
  const std::string key = message.substr(0, end);
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot + 1 == key.size() || key.back() == '.') return "";
  const std::string_view section(key.data(), dot);
  for (const char* s : {"specimen", "material", "test", "solver", "output"})
    if (section == s) return key;
  return "";
}

}  // namespace

std::string in_case_context(const Case& c, const std::vector<std::string>& overrides, const std::string& message) {
  const auto starts_with = [&](const std::string& prefix) {
    return !prefix.empty() && message.compare(0, prefix.size(), prefix) == 0;
  };
  if (starts_with(c.file) || starts_with("--set ") || starts_with(c.specimen.file)) return message;
  if (const std::string key = leading_key(message); !key.empty()) {
    const yaml::Document doc(c.file, "case", overrides);
    return fmt::format("{}: {}", doc.origin(key), message);
  }
  if (c.specimen.shape == SpecimenShape::packing && message.find("packing") != std::string::npos)
    return fmt::format("{}: {}", c.specimen.file, message);
  return fmt::format("{}: {}", c.file, message);
}

}  // namespace cdem
