// rfptbench render in a build without render/ (RFPT_WITH_RENDER=OFF, e.g. a
// compute node without OSMesa and FFmpeg): the subcommand exists and says why
// it cannot run.
#include <cstdio>

#include "cli/commands.h"

namespace rfpt::cli {

Command AddRenderCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "render",
      "Unavailable: this rfptbench was built with RFPT_WITH_RENDER=OFF");
  sub->allow_extras();
  return {sub, [] {
            std::fprintf(stderr,
                         "rfptbench: error: render is not in this build "
                         "(configured with -DRFPT_WITH_RENDER=OFF); rebuild "
                         "with -DRFPT_WITH_RENDER=ON\n");
            return static_cast<int>(kBadInput);
          }};
}

}  // namespace rfpt::cli
