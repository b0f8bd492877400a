// Bad user input: every problem with a run's keys or a sweep file, each
// naming its key (or file location) and what is wrong. The CLI answers a
// SpecError with exit code 2 and writes nothing.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace jumpsweep {

// One problem with user input: the key (or file location) and what is wrong.
struct SpecIssue {
  std::string key;
  std::string message;
};

// what() lists every issue, one per line ("key: message").
class SpecError : public std::invalid_argument {
 public:
  explicit SpecError(std::vector<SpecIssue> issues);
  SpecError(const std::string& key, const std::string& message)
      : SpecError(std::vector<SpecIssue>{{key, message}}) {}
  const std::vector<SpecIssue>& issues() const { return issues_; }

 private:
  std::vector<SpecIssue> issues_;
};

}  // namespace jumpsweep
