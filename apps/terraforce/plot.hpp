#pragma once
// Runs tools/plot.py with Debian's interpreter (which python3-matplotlib serves).

#include <fmt/format.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace terraforce::app {

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Returns true on success; prints a warning (results stay valid) otherwise.
inline bool run_plot(const std::vector<std::string>& args) {
  const char* env = std::getenv("TERRAFORCE_PLOT_SCRIPT");
  std::string cmd = "/usr/bin/python3 " + shell_quote(env ? env : TERRAFORCE_PLOT_SCRIPT);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  if (std::system(cmd.c_str()) != 0) {
    fmt::print(stderr, "terraforce: warning: plotting failed ({}); data files are complete\n", cmd);
    return false;
  }
  return true;
}

}  // namespace terraforce::app
