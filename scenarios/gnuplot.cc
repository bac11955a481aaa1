#include "scenarios/gnuplot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace ingress::scenarios {

Status PlotToFile(const std::string& body, const std::string& path) {
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  // `unset output` closes the file before gnuplot exits, so the rename moves a finished picture.
  const std::string script =
      "set output \"" + Quoted(temporary) + "\"\n" + body + "\nunset output\n";
  // stderr to /dev/null: a warning about fonts is not an error; the exit status says if it failed.
  FILE* pipe = popen("gnuplot 2>/dev/null", "w");
  if (pipe == nullptr) return Error{"gnuplot", "cannot start it (is gnuplot-nox installed?)"};
  const std::size_t written = std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = pclose(pipe);
  std::error_code ec;
  if (written != script.size() || status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temporary, ec);
    return Error{"gnuplot", WIFEXITED(status) && WEXITSTATUS(status) == 127
                                ? "not installed (Debian package gnuplot-nox)"
                                : "the figure script failed"};
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return Error{path, "cannot move the figure into place"};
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
