// host_memory.cpp: see host_memory.h.
#include "common/host_memory.h"

#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"

namespace ls {
namespace {

uint64_t g_limit = 0;         // --max-memory; 0: the machine's available memory
uint64_t g_device_limit = 0;  // --max-device-memory; 0: the device's own figures

// MemAvailable of /proc/meminfo in bytes, read once; UINT64_MAX when unknown.
uint64_t machine_available() {
  static const uint64_t available = [] {
    std::ifstream meminfo("/proc/meminfo");
    for (std::string line; std::getline(meminfo, line);) {
      std::istringstream fields(line);
      std::string key;
      uint64_t kib = 0;
      if (fields >> key >> kib && key == "MemAvailable:") return kib * 1024;
    }
    return std::numeric_limits<uint64_t>::max();
  }();
  return available;
}

// Bytes as GiB, or MiB below one GiB (the units of --max-memory).
std::string size_text(uint64_t bytes) {
  if (bytes >= (uint64_t{1} << 30)) return fmt::format("{:.2f} GiB", static_cast<double>(bytes) / (1 << 30));
  return fmt::format("{:.2f} MiB", static_cast<double>(bytes) / (1 << 20));
}

}  // namespace

void set_host_memory_limit(uint64_t bytes) { g_limit = bytes; }

uint64_t host_memory_limit() { return g_limit ? g_limit : machine_available(); }

void set_device_memory_limit(uint64_t bytes) { g_device_limit = bytes; }

uint64_t device_memory_limit() { return g_device_limit; }

void require_host_memory(uint64_t bytes, const std::string& what, const std::string& lower) {
  const uint64_t limit = host_memory_limit();
  if (bytes <= limit) return;
  throw MemoryRefused(fmt::format("{} needs {}, more than the memory limit of {} ({}); {}", what, size_text(bytes),
                                  size_text(limit),
                                  g_limit ? "--max-memory" : "the machine's available memory; --max-memory sets another", lower),
                      bytes, limit);
}

}  // namespace ls
