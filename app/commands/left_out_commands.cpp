// left_out_commands.cpp: the subcommands that the GPU bundle (CMakeLists.txt's
// linespace_bundle, gpu/bundle/) leaves out, since they need Embree,
// OpenImageIO or a window. Each is still listed by --help, and running it says
// in one line that this build has not got it.
#include "commands.h"
#include "common/error.h"

namespace ls {

void add_left_out_commands(CLI::App& app) {
  const char* const left_out[][2] = {{"compare", "Embree and OpenImageIO"}, {"accuracy", "Embree and OpenImageIO"},
                                     {"report", "Embree and OpenImageIO"},  {"stress", "Embree"},
                                     {"explain", "OpenImageIO"},            {"view", "a window"}};
  for (const auto& [name, needs] : left_out) {
    CLI::App* cmd = app.add_subcommand(name, std::string("(not in this build: needs ") + needs + ")");
    cmd->allow_extras();
    const std::string message = std::string("'") + name + "' is not in this build (the GPU bundle leaves out " +
                                needs + "); run it from the full build (bash build.sh)";
    cmd->callback([message] { throw Error(message); });
  }
}

}  // namespace ls
