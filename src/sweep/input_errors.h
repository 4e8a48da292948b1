// Which of the library's errors mean that the user's input is wrong (a name, a
// file, an option, a folder): the CLI's exit status 2, the Python module's
// ValueError. Here, at the top of the libraries, because the sweep store's
// error is one of them.
#pragma once

#include <exception>

namespace rfpt {

// ModelError, ScenarioError, OutputError, StoreError, ControllerFailure and
// std::invalid_argument (render/'s RenderError is the CLI's to add).
bool IsBadInput(const std::exception& e);

}  // namespace rfpt
