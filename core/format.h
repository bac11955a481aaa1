// printf-style text from up to three numbers, for the reasons results give when something is not
// found ("... holds 0.014 m^2, less than floor.min_area = 0.020 m^2").
#ifndef INGRESS_CORE_FORMAT_H_
#define INGRESS_CORE_FORMAT_H_

#include <cstdio>
#include <string>

namespace ingress {

inline std::string Format(const char* format, double a, double b = 0, double c = 0) {
  char text[256];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

}  // namespace ingress

#endif  // INGRESS_CORE_FORMAT_H_
