// The error every scenario reader throws for bad input: the message names the
// file (or "--set") and the key, then says what is wrong.
#pragma once

#include <stdexcept>

namespace regolith {

struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace regolith
