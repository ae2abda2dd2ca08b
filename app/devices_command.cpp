// devices_command.cpp: `linespace devices`: the OpenCL platforms and devices,
// with the index and name that `--device` takes.
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "gpu/opencl_context.h"

namespace ls {
namespace {

std::string gib(uint64_t bytes) { return fmt::format("{:.1f} GiB", static_cast<double>(bytes) / (1ull << 30)); }

void run_devices() {
  const std::vector<OpenClDeviceInfo> devices = list_opencl_devices();
  if (devices.empty()) {
    std::printf("no OpenCL platform or device found (install an OpenCL driver, e.g. pocl-opencl-icd)\n");
    return;
  }
  const int chosen = choose_opencl_device(devices, "").index;
  std::printf("%-6s %-5s %-12s %-12s %-5s %-6s %s\n", "index", "type", "global mem", "max alloc", "fp64", "units",
              "name (platform)");
  for (const OpenClDeviceInfo& d : devices)
    std::printf("%-6s %-5s %-12s %-12s %-5s %-6u %s (%s)\n",
                fmt::format("{}{}", d.index, d.index == chosen ? "*" : "").c_str(), d.type.c_str(),
                gib(d.global_memory).c_str(), gib(d.max_alloc).c_str(), d.fp64 ? "yes" : "no", d.compute_units,
                d.name.c_str(), d.platform_name.c_str());
  std::printf("* the default device (first GPU, else first CPU device); choose another with --device INDEX|NAME\n");
}

}  // namespace

void add_devices_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("devices", "List the OpenCL devices that --backend opencl can use");
  cmd->callback([] { run_devices(); });
}

}  // namespace ls
