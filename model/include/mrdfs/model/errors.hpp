// Errors of the model, after CBMC's split between bad input and bugs.
//
// Bad input (a graph with a self-loop, k = 0, a trace that does not replay) is
// reported by throwing InputError, whose message names what was wrong and where;
// the CLI turns it into exit code 2. A broken invariant of the model itself is a
// bug: MRDFS_INVARIANT aborts with the condition, the file and the line, and is
// never used to validate input.
#pragma once

#include <stdexcept>
#include <string>

namespace mrdfs {

// Thrown for input that the model cannot accept; the message is for the user.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown when an instance exceeds a representation limit of the model
// (degree above 254, more than 254 robots, a departure counter above 255).
class ModelLimit : public InputError {
 public:
  using InputError::InputError;
};

[[noreturn]] void invariant_failure(const char* condition, const char* file, int line,
                                    const char* message);

}  // namespace mrdfs

#define MRDFS_INVARIANT(condition, message)                                        \
  do {                                                                             \
    if (!(condition)) ::mrdfs::invariant_failure(#condition, __FILE__, __LINE__, \
                                                 message);                        \
  } while (false)

#define MRDFS_UNREACHABLE(message) \
  ::mrdfs::invariant_failure("unreachable", __FILE__, __LINE__, message)
