#pragma once
/// Error tiers (STYLE.md habit 8): FORESIGHT_CHECK aborts on programmer errors and is always
/// on; user input errors throw std::invalid_argument through the helpers below, with a message
/// naming the field, the value and what is allowed.
#include <string>

namespace foresight {

[[noreturn]] void checkFailed(const char* condition, const char* file, int line,
                              const std::string& message);

/// Throws std::invalid_argument("<field>: <what>").
[[noreturn]] void throwInvalid(const std::string& field, const std::string& what);

/// Requires lo <= value <= hi (finite), else throws naming `field` and the allowed range.
void requireInRange(const std::string& field, double value, double lo, double hi);
/// Requires value > lo (finite).
void requireAbove(const std::string& field, double value, double lo);

}  // namespace foresight

#define FORESIGHT_CHECK(cond, msg)                                   \
  do {                                                               \
    if (!(cond)) ::foresight::checkFailed(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)
