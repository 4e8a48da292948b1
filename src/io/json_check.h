// A strict check of JSON text (RFC 8259's grammar), for JSON that comes from
// outside the writer (a store's header) before it is embedded in a report.
#pragma once

#include <string>
#include <string_view>

namespace rfpt {

// Empty when `text` is one valid JSON value (surrounded by white space at
// most); else what is wrong and at which byte.
std::string JsonSyntaxError(std::string_view text);

}  // namespace rfpt
