#pragma once
// A problem the user can fix from the command line (a folder in the way, a malformed --seeds):
// the program says what it is and exits with code 2, before any run.
#include <stdexcept>

namespace shearbox {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shearbox
