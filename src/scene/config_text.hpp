#pragma once
// A configuration table as TOML text, for the config.toml each run writes beside its results.
// toml++ as Debian builds it writes every float in 17 digits (0.059999999999999998 for 0.06), so
// the numbers are written here, each in the fewest digits that read back as the same double; the
// rest (strings, integers, booleans, dates) as toml++ writes them. The text parses back to an
// equal table: a resumed run reads it.
#include <string>

#include <toml++/toml.h>

namespace shearbox {

std::string config_text(const toml::table& table);

}  // namespace shearbox
