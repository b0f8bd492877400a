// Standard output that remembers why a write failed. std::cout only turns
// bad on a short write (a full disk, /dev/full, an I/O error) and the errno
// is gone by the time the command ends; this buffer writes fd 1 itself and
// keeps the first failure, so `jumpsweep` can exit 4 saying why. Like C's
// stdout it is line-buffered on a terminal and fully buffered otherwise.
// Not thread-safe (std::cout on C's stdout was): only the CLI's main thread
// writes standard output; progress and engine messages go to std::cerr.
#pragma once

#include <streambuf>
#include <string>
#include <vector>

namespace jumpsweep::cli {

class CheckedStdout : public std::streambuf {
 public:
  CheckedStdout();
  // "" while every byte was written, else the first failure's strerror.
  const std::string& failure() const { return failure_; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  bool Drain();  // writes the buffer out; false (and failure_ set) on an error

  std::vector<char> buffer_;
  std::string failure_;
  bool line_buffered_ = false;  // a terminal: each line as it is complete
};

}  // namespace jumpsweep::cli
