#include "format.hpp"

#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <vector>

namespace fibnet {

// Negative zero is written 0: the same number, and one spelling of it (a lateral stretch of
// exactly 1 gives Poisson's ratio -0 / h).
std::string fmt(double x) {
  if (x == 0) x = 0;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string shortest(double x) {
  if (x == 0) x = 0;  // (as fmt)
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string strf(const char* format, ...) {
  va_list ap, again;
  va_start(ap, format);
  va_copy(again, ap);
  const int n = std::vsnprintf(nullptr, 0, format, ap);
  va_end(ap);
  std::vector<char> buf(n > 0 ? n + 1 : 1);
  std::vsnprintf(buf.data(), buf.size(), format, again);
  va_end(again);
  return std::string(buf.data(), n > 0 ? n : 0);
}

}  // namespace fibnet
