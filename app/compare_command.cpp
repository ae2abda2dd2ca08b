// compare_command.cpp: `linespace compare A.ids B.ids`: how many pixels differ.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "common/error.h"
#include "common/output_files.h"

namespace ls {

void add_compare_command(CLI::App& app) {
  auto files = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* cmd = app.add_subcommand("compare", "Count pixels whose primitive ids differ between two id maps");
  cmd->add_option("a", files->first, "First id map")->required();
  cmd->add_option("b", files->second, "Second id map")->required();
  cmd->callback([files] {
    const auto a = read_ids(files->first);
    const auto b = read_ids(files->second);
    if (a.size() != b.size())
      throw Error("id maps differ in size: " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + " pixels");
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
    std::printf("%zu of %zu pixels differ (%.4f%%)\n", differ, a.size(), a.empty() ? 0.0 : 100.0 * differ / a.size());
  });
}

}  // namespace ls
