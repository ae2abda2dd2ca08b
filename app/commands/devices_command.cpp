// devices_command.cpp: `linespace devices [--json FILE]`: the OpenCL platforms
// and devices, with the index and name that `--device` takes; --json also
// writes them with their OpenCL and driver versions (the GPU bundle's run
// reports the device it measured with it).
#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common/outputs/output_files.h"
#include "gpu/opencl_context.h"

namespace ls {
namespace {

std::string gib(uint64_t bytes) { return fmt::format("{:.1f} GiB", static_cast<double>(bytes) / (1ull << 30)); }

void write_devices_json(const std::string& path, const std::vector<OpenClDeviceInfo>& devices, int chosen) {
  nlohmann::json list = nlohmann::json::array();
  for (const OpenClDeviceInfo& d : devices)
    list.push_back({{"index", d.index}, {"default", d.index == chosen}, {"platform", d.platform_name},
                    {"name", d.name}, {"type", d.type}, {"version", d.version}, {"driver_version", d.driver},
                    {"global_memory", d.global_memory}, {"max_alloc", d.max_alloc},
                    {"compute_units", d.compute_units}, {"fp64", d.fp64},
                    {"correctly_rounded_divide_sqrt", d.correctly_rounded_sqrt}});
  write_text(path, nlohmann::json{{"devices", list}}.dump(2) + "\n");
}

void run_devices(const std::string& json) {
  const std::vector<OpenClDeviceInfo> devices = list_opencl_devices();
  const int chosen = devices.empty() ? -1 : choose_opencl_device(devices, "").index;
  if (!json.empty()) write_devices_json(json, devices, chosen);
  if (devices.empty()) {
    std::printf("no OpenCL platform or device found (install an OpenCL driver, e.g. pocl-opencl-icd)\n");
    return;
  }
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
  auto json = std::make_shared<std::string>();
  cmd->add_option("--json", *json, "Also write the devices, with their OpenCL and driver versions, as JSON");
  cmd->callback([json] { run_devices(*json); });
}

}  // namespace ls
