#include <cmath>
#include <stdexcept>

#include "cli/commands.h"
#include "control/registry.h"

namespace rfpt::cli {

CLI::Validator PositiveSeconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) ||
            v <= 0) {
          return "expected a positive number of seconds, got " + text;
        }
        return {};
      },
      "SECONDS>0");
}

std::vector<std::string> SplitList(const std::string& list,
                                   const std::string& what) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = list.find(',', start);
    std::string item = list.substr(start, comma - start);
    if (item.empty())
      throw std::invalid_argument("empty " + what + " name in \"" + list +
                                  "\"");
    items.push_back(std::move(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

std::vector<std::string> ParseControllerList(const std::string& list) {
  std::vector<std::string> names;
  if (list == "all") {
    for (const ControllerInfo& c : AllControllers()) names.emplace_back(c.name);
    return names;
  }
  for (std::string& name : SplitList(list, "controller")) {
    ControllerNamed(name);  // throws for an unknown name
    names.push_back(std::move(name));
  }
  return names;
}

}  // namespace rfpt::cli
