#include "app/input_context.hpp"

#include <regex>

#include <fmt/format.h>

#include "io/yaml_schema.hpp"

namespace cdem {

std::string in_case_context(const Case& c, const std::vector<std::string>& overrides, const std::string& message) {
  const auto starts_with = [&](const std::string& prefix) {
    return !prefix.empty() && message.compare(0, prefix.size(), prefix) == 0;
  };
  if (starts_with(c.file) || starts_with("--set ") || starts_with(c.specimen.file)) return message;
  static const std::regex leading_key(R"(^((specimen|material|test|solver|output)(\.[a-z_]+)+)[ :])");
  std::smatch m;
  if (std::regex_search(message, m, leading_key)) {
    const yaml::Document doc(c.file, "case", overrides);
    const std::string origin = doc.origin(m[1].str());
    return origin == m[1].str() ? message : fmt::format("{}: {}", origin, message);
  }
  if (c.specimen.shape == "packing" && message.find("packing") != std::string::npos)
    return fmt::format("{}: {}", c.specimen.file, message);
  return fmt::format("{}: {}", c.file, message);
}

}  // namespace cdem
