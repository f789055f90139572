// PB_CHECK: aborts on a violated invariant (a programmer error), printing file:line and a message.
// Never use it for bad input; return a Status instead.
#pragma once

#include <cstdlib>
#include <iostream>
#include <sstream>

namespace perceptbench::internal {

class CheckFailure {
 public:
  CheckFailure(const char* file, int line, const char* condition) {
    stream_ << file << ":" << line << ": check failed: " << condition << " ";
  }
  [[noreturn]] ~CheckFailure() {
    std::cerr << stream_.str() << std::endl;
    std::abort();
  }
  std::ostream& stream() { return stream_; }

 private:
  std::ostringstream stream_;
};

// Lets `PB_CHECK(c) << msg` compile as a void expression.
struct Voidify {
  void operator&(std::ostream&) {}
};

}  // namespace perceptbench::internal

#define PB_CHECK(condition)                                        \
  (condition) ? (void)0                                            \
              : ::perceptbench::internal::Voidify() &              \
                    ::perceptbench::internal::CheckFailure(        \
                        __FILE__, __LINE__, #condition)            \
                        .stream()
