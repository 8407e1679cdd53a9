// Runs a shell command and returns its standard output ("" when it fails to start or exits non-zero).
#pragma once

#include <cstdio>
#include <string>

namespace radreg::test {

inline std::string run_command(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[65536];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  return pclose(p) == 0 ? out : std::string();
}

}  // namespace radreg::test
