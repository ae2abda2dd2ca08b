// host_memory.h: memory refused before it is taken, on the host.
//
// A build predicts the bytes of its buffers before it allocates them (the
// voxel grid from its voxel count and the candidates it counted, the line
// space from its shaft entries, its candidate lists as they grow) and asks
// require_host_memory first. A request above the limit is one ls::Error that
// names the need, the limit and the options that lower the need, within
// seconds, instead of an allocation failure or the kernel's OOM killer after
// minutes of work. The limit is the memory the machine has available when
// the program starts (MemAvailable of /proc/meminfo), unless --max-memory sets
// one (every command's scene options). The OpenCL device's own limits are
// checked beside it (OpenClContext::require_memory); --max-device-memory
// lowers them, to run as on a smaller device (and to test the refusals).
#ifndef LINESPACE_COMMON_HOST_MEMORY_H
#define LINESPACE_COMMON_HOST_MEMORY_H

#include <cstdint>
#include <string>

#include "common/error.h"

namespace ls {

// The error of a refused request: its need and the limit it exceeds, so that a
// caller that can go on without the buffer (report, a sort that does not fit)
// can say what it would have needed.
struct MemoryRefused : Error {
  MemoryRefused(const std::string& message, uint64_t need_bytes, uint64_t limit_bytes)
      : Error(message), need(need_bytes), limit(limit_bytes) {}
  uint64_t need, limit;
};

// Set the limit in bytes (--max-memory); 0 goes back to the machine's available memory.
void set_host_memory_limit(uint64_t bytes);
// The limit in bytes; UINT64_MAX when it is the machine's and that is unknown.
uint64_t host_memory_limit();
// Throws MemoryRefused (an ls::Error) when `what` needs more than the limit: "<what> needs 7.50 GiB,
// more than the memory limit of 2.00 GiB (<where the limit comes from>); <lower>".
void require_host_memory(uint64_t bytes, const std::string& what,
                         const std::string& lower = "use a coarser --grid or fewer --patches");
// Lower the OpenCL device's memory as every check and budget sees it
// (--max-device-memory): at most `bytes` of global memory and at most `bytes`
// per buffer; 0 keeps the device's own CL_DEVICE_GLOBAL_MEM_SIZE and
// CL_DEVICE_MAX_MEM_ALLOC_SIZE.
void set_device_memory_limit(uint64_t bytes);
uint64_t device_memory_limit();  // 0: none set

}  // namespace ls

#endif
