// Options of `regolith phantom` and its entry point.
#pragma once

#include "preprocessing/phantom.hpp"

#include <filesystem>

namespace regolith {

struct PhantomCommandOptions {
  prep::PhantomSpec spec;
  std::filesystem::path out, truth;
  bool quiet = false;
};

int phantom_command(const PhantomCommandOptions& options);

}  // namespace regolith
