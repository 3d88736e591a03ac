// Running the regolith tool as a user would, for the command-line tests: a
// command line in, exit status and output out; scratch directories.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace regolith::test {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string output;
};

inline Result run(const std::string& args) {
  static int count = 0;
  const fs::path log = fs::temp_directory_path() /
                       ("regolith-cli-" + std::to_string(::getpid()) + "-" + std::to_string(++count) + ".log");
  const std::string cmd = std::string(REGOLITH_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int raw = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str()};
}

inline std::size_t lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

inline fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("regolith-cli-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace regolith::test
