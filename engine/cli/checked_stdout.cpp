#include "engine/cli/checked_stdout.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace jumpsweep::cli {

CheckedStdout::CheckedStdout() : buffer_(1 << 16), line_buffered_(::isatty(STDOUT_FILENO) == 1) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

bool CheckedStdout::Drain() {
  const char* p = pbase();
  while (p < pptr()) {
    const ssize_t n = ::write(STDOUT_FILENO, p, static_cast<size_t>(pptr() - p));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (failure_.empty()) failure_ = n < 0 ? std::strerror(errno) : "short write";
      setp(buffer_.data(), buffer_.data() + buffer_.size());  // drop the rest
      return false;
    }
    p += n;
  }
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return true;
}

CheckedStdout::int_type CheckedStdout::overflow(int_type c) {
  if (!failure_.empty() || !Drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  if (line_buffered_ && traits_type::eq_int_type(c, '\n') && !Drain()) return traits_type::eof();
  return traits_type::not_eof(c);
}

std::streamsize CheckedStdout::xsputn(const char* s, std::streamsize n) {
  const std::streamsize done = std::streambuf::xsputn(s, n);
  if (line_buffered_ && std::memchr(s, '\n', static_cast<size_t>(done)) != nullptr) Drain();
  return done;
}

int CheckedStdout::sync() { return failure_.empty() && Drain() ? 0 : -1; }

}  // namespace jumpsweep::cli
