#include "mrdfs/model/errors.hpp"

#include <cstdio>
#include <cstdlib>

namespace mrdfs {

void invariant_failure(const char* condition, const char* file, int line, const char* message) {
  std::fprintf(stderr, "mrdfs: internal error (a bug, please report it): %s\n  at %s:%d: %s\n",
               message, file, line, condition);
  std::abort();
}

}  // namespace mrdfs
