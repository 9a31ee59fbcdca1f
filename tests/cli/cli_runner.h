#pragma once
// Runs the `foresight` executable as a user does (through the shell, output captured).
#include <array>
#include <cstdio>
#include <string>

namespace foresight::test {

struct CliResult {
  int code;
  std::string output;  ///< stdout and stderr together
};

/// `args` are shell words (the tests quote their own paths).
inline CliResult runCli(const std::string& args) {
  const std::string cmd = std::string(FORESIGHT_CLI_PATH) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

}  // namespace foresight::test
