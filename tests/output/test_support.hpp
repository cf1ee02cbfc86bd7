#pragma once
// Helpers shared by the output tests.
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_files.hpp"

namespace shearbox::test {

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep && sep == ',') parts.emplace_back();
  return parts;
}

inline std::vector<std::string> lines_of(const std::filesystem::path& p) { return split(read_text(p), '\n'); }

}  // namespace shearbox::test
