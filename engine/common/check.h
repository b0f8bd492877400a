// JS_CHECK: an internal invariant, a condition that cannot be false on any
// input the engine accepts (bad input is a SpecError; a numerical failure is
// a `failed` result). When it is false anyway the engine has a bug: it throws
// InternalError naming the condition and where it sits, which the CLI
// reports as an internal error (exit 1), rather than going on with corrupt
// state. It is checked in every build type; keep it off the per-step hot path.
#pragma once

#include <stdexcept>
#include <string>

namespace jumpsweep {

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] inline void FailCheck(const char* condition, const char* file, int line,
                                   const std::string& message) {
  throw InternalError(std::string("internal error: ") + file + ":" + std::to_string(line) +
                      ": check '" + condition + "' failed" +
                      (message.empty() ? "" : ": " + message));
}

}  // namespace jumpsweep

#define JS_CHECK(condition, message)                                            \
  do {                                                                          \
    if (!(condition)) ::jumpsweep::FailCheck(#condition, __FILE__, __LINE__, (message)); \
  } while (false)
