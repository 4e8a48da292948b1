// The one exception type of the rendering library.
#pragma once

#include <stdexcept>

namespace rfpt::render {

// A video that cannot be rendered or written; the message is one line naming
// the problem.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rfpt::render
