#include "foresight/common/check.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace foresight {

void checkFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "foresight: internal check failed: %s at %s:%d: %s\n", condition, file,
               line, message.c_str());
  std::abort();
}

void throwInvalid(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void requireInRange(const std::string& field, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    throwInvalid(field, "got " + num(value) + ", allowed [" + num(lo) + ", " + num(hi) + "]");
  }
}

void requireAbove(const std::string& field, double value, double lo) {
  if (!std::isfinite(value) || value <= lo) {
    throwInvalid(field, "got " + num(value) + ", must be finite and > " + num(lo));
  }
}

}  // namespace foresight
