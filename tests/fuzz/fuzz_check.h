// Shared by the libFuzzer harnesses (tests/fuzz/*_fuzz.cpp): an invariant
// that fails aborts, which libFuzzer reports as a crash and saves the input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#define FUZZ_CHECK(cond, what)                                                             \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::fprintf(stderr, "%s:%d: invariant failed: %s: %s\n", __FILE__, __LINE__, #cond, \
                   std::string(what).c_str());                                             \
      std::abort();                                                                        \
    }                                                                                      \
  } while (0)

// An exception the harness does not expect: report its message and abort.
[[noreturn]] inline void FuzzUnexpected(const char* where, const std::exception* e) {
  std::fprintf(stderr, "%s: unexpected exception: %s\n", where,
               e ? e->what() : "(not std::exception)");
  std::abort();
}
