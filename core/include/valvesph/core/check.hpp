// Always-on checks with streamed context; libraries throw vsph::Error, only main exits.
#pragma once
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vsph {

/// The one exception type of the project: its message is the one line main prints.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// The text of a tool's one-line error for `e`; a failed allocation becomes a sentence.
inline std::string error_text(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "out of memory: the machine could not hold this run (use a coarser resolution, "
           "fewer threads or a larger machine)";
  return e.what();
}

}  // namespace vsph

/// VSPH_CHECK(cond, "context " << value): throws vsph::Error with the streamed message.
#define VSPH_CHECK(cond, msg)                    \
  do {                                           \
    if (!(cond)) {                               \
      std::ostringstream vsph_check_os_;         \
      vsph_check_os_ << msg;                     \
      throw ::vsph::Error(vsph_check_os_.str()); \
    }                                            \
  } while (0)

/// VSPH_FAIL("context " << value): throws unconditionally.
#define VSPH_FAIL(msg) VSPH_CHECK(false, msg)
