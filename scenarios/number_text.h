// Numbers as the scenario, gates and sweep texts write them: parsed whole (no trailing text) and
// finite, and formatted back the short way for messages.
#ifndef INGRESS_SCENARIOS_NUMBER_TEXT_H_
#define INGRESS_SCENARIOS_NUMBER_TEXT_H_

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

namespace ingress::scenarios {

// The number `text` spells, or nullopt when it is not one number, or not finite.
inline std::optional<double> ParseFiniteNumber(const std::string& text) {
  std::istringstream in(text);
  double value = NAN;
  in >> value;
  if (in.fail() || !in.eof() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// "0.25", "1e+09": the stream's default, as people read it in a message.
inline std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_NUMBER_TEXT_H_
