#include "scenarios/gnuplot.h"

#include <sys/wait.h>

#include <cstdio>
#include <sstream>

namespace ingress::scenarios {

Status RunGnuplot(const std::string& script) {
  // stderr to /dev/null: a warning about fonts is not an error; the exit status says if it failed.
  FILE* pipe = popen("gnuplot 2>/dev/null", "w");
  if (pipe == nullptr) return Error{"gnuplot", "cannot start it (is gnuplot-nox installed?)"};
  const std::size_t written = std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = pclose(pipe);
  if (written != script.size() || status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return Error{"gnuplot", WIFEXITED(status) && WEXITSTATUS(status) == 127
                                ? "not installed (Debian package gnuplot-nox)"
                                : "the figure script failed"};
  }
  return OkStatus();
}

std::string DataBlock(const std::string& name, const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(9);
  out << '$' << name << " << EOD\n";
  for (const double v : values) out << v << '\n';
  out << "EOD\n";
  return out.str();
}

std::string DataBlock(const std::string& name,
                      const std::vector<std::pair<double, double>>& points) {
  std::ostringstream out;
  out.precision(9);
  out << '$' << name << " << EOD\n";
  for (const auto& [x, y] : points) out << x << ' ' << y << '\n';
  out << "EOD\n";
  return out.str();
}

std::string Quoted(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c != '\n') out += c;
  }
  return out;
}

}  // namespace ingress::scenarios
