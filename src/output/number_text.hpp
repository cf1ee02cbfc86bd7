#pragma once
// Numbers as every output file writes them, one definition for the CSVs and the VTP files: a
// double in fmt's fewest digits that read back as the same double (exact, as 17 digits are, and
// with the format compiled written in a quarter of their time: docs/performance.md item 39), an
// integer in decimal.
#include <cstdint>
#include <string>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace shearbox {

// The longest shortest-digits double is 24 characters (-2.2250738585072014e-308), the longest
// int64 20.
inline constexpr std::size_t kNumberTextMax = 32;

inline void append_number(std::string& out, double value) {
  char digits[kNumberTextMax];
  out.append(digits, fmt::format_to(digits, FMT_COMPILE("{}"), value));
}

inline void append_number(std::string& out, std::int64_t value) {
  char digits[kNumberTextMax];
  out.append(digits, fmt::format_to(digits, FMT_COMPILE("{}"), value));
}

}  // namespace shearbox
