// Numbers and text as every layer writes them: the one place their spelling is decided.
#pragma once
#include <string>

namespace fibnet {

// %.17g: the shortest printf format that round-trips every double (the data columns).
// Negative zero is written "0" by both.
std::string fmt(double x);
// The shortest decimal that reads back to the same double (std::to_chars): header values,
// where people read them (param.B = 3.8, not 3.7999999999999998).
std::string shortest(double x);
// printf into a string, of any length.
std::string strf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace fibnet
