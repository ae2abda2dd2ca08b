// opencl_context.h: the OpenCL device, its queue and the embedded kernel programs.
//
// One place for everything that talks to the OpenCL runtime:
//   * device choice (`--device NAME|INDEX`): INDEX counts the devices of all
//     platforms in the order `linespace devices` lists them; NAME picks the
//     first device whose name (or platform name) contains it, ignoring case;
//     the default is the first GPU, else the first CPU device (PoCL), else the
//     first device of any kind;
//   * every OpenCL call's status goes through cl_check, which throws ls::Error
//     naming the call and the error (CL_OUT_OF_RESOURCES, ...);
//   * programs are built from the embedded sources (embedded_sources.h) with
//     their `#include "x.h"` lines resolved from the same table, with options
//     that keep the arithmetic exact; a build failure throws with the build log;
//   * buffers are checked against CL_DEVICE_MAX_MEM_ALLOC_SIZE and the
//     device's global memory before they are made, naming the bytes needed.
#ifndef LINESPACE_GPU_OPENCL_CONTEXT_H
#define LINESPACE_GPU_OPENCL_CONTEXT_H

#ifndef CL_TARGET_OPENCL_VERSION
#define CL_TARGET_OPENCL_VERSION 120
#endif
#include <CL/cl.h>

#include <cstdint>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace ls {

// The OpenCL name of a status code ("CL_OUT_OF_RESOURCES"), or "OpenCL error N".
std::string opencl_error_name(cl_int status);

// Throws ls::Error("OpenCL: <what> failed: <error name>") unless status is CL_SUCCESS.
void cl_check(cl_int status, const std::string& what);

struct OpenClDeviceInfo {
  int index = 0;  // position among all devices of all platforms
  cl_platform_id platform = nullptr;
  cl_device_id device = nullptr;
  std::string platform_name, name, type, version, driver;
  uint64_t global_memory = 0;  // CL_DEVICE_GLOBAL_MEM_SIZE (in a context: at most --max-device-memory)
  uint64_t max_alloc = 0;      // CL_DEVICE_MAX_MEM_ALLOC_SIZE (likewise)
  bool memory_lowered = false; // a context lowered one of them to --max-device-memory
  uint32_t compute_units = 0;
  bool fp64 = false;                     // cl_khr_fp64 (ray_triangle.h's fallback is double)
  bool correctly_rounded_sqrt = false;   // CL_FP_CORRECTLY_ROUNDED_DIVIDE_SQRT for float
};

// All devices of all platforms; empty when there is no OpenCL platform at all.
std::vector<OpenClDeviceInfo> list_opencl_devices();

// The device `choice` picks among `devices` ("" for the default; see top);
// throws ls::Error when there is none or the choice matches none.
const OpenClDeviceInfo& choose_opencl_device(const std::vector<OpenClDeviceInfo>& devices, const std::string& choice);

// Owns one cl_mem.
class OpenClBuffer {
 public:
  OpenClBuffer() = default;
  OpenClBuffer(cl_mem mem, size_t bytes) : mem_(mem), bytes_(bytes) {}
  OpenClBuffer(OpenClBuffer&& other) noexcept { *this = std::move(other); }
  OpenClBuffer& operator=(OpenClBuffer&& other) noexcept;
  OpenClBuffer(const OpenClBuffer&) = delete;
  OpenClBuffer& operator=(const OpenClBuffer&) = delete;
  ~OpenClBuffer();
  cl_mem get() const { return mem_; }
  size_t bytes() const { return bytes_; }

 private:
  cl_mem mem_ = nullptr;
  size_t bytes_ = 0;
};

// Owns one cl_kernel. Its arguments are set by name, as the kernel's source
// names its parameters: arg("offset_LS", buffer), arg("patches", cl_int{n}).
// The names, kinds and scalar types come from the kernel itself (the program
// is built with -cl-kernel-arg-info; clGetKernelArgInfo), so the host cannot
// pass an argument in the wrong place: an unknown name, a buffer for a
// scalar (or the reverse), a scalar of another type (cl_int for a `uint`
// parameter, say) or a run with an argument left unset is an ls::Error that
// names the kernel and the argument.
class OpenClKernel {
 public:
  OpenClKernel() = default;
  // Reads the kernel's parameter names and types.
  OpenClKernel(cl_kernel kernel, std::string name);
  OpenClKernel(OpenClKernel&& other) noexcept { *this = std::move(other); }
  OpenClKernel& operator=(OpenClKernel&& other) noexcept;
  OpenClKernel(const OpenClKernel&) = delete;
  OpenClKernel& operator=(const OpenClKernel&) = delete;
  ~OpenClKernel();
  cl_kernel get() const { return kernel_; }
  const std::string& name() const { return name_; }

  struct LocalBytes {
    size_t bytes;
  };
  // A `__global` or `__constant` pointer parameter; a buffer that holds no
  // cl_mem is passed as NULL.
  OpenClKernel& arg(const std::string& parameter, const OpenClBuffer& b);
  // A `__local` pointer parameter of `bytes`.
  OpenClKernel& arg(const std::string& parameter, LocalBytes l);
  // A scalar parameter, by value, of exactly the host type of its OpenCL
  // type (cl_int for int, cl_uint for uint, cl_ulong for ulong, ...).
  template <class T, class = std::enable_if_t<std::is_arithmetic_v<T>>>
  OpenClKernel& arg(const std::string& parameter, T value) {
    return set_scalar(parameter, opencl_scalar_name<T>(), sizeof(T), &value);
  }
  // Throws ls::Error naming the first parameter that no arg() has set.
  void require_all_set() const;
  // The buffers set on this kernel, largest first, with their sizes
  // ("rgb 2.07 MiB, ids 2.76 MiB"): what a launch that ran out of memory needed.
  std::string buffer_sizes() const;

 private:
  struct Parameter {
    std::string name;
    std::string type;  // the OpenCL type name: "uint", "float*", ...
    cl_kernel_arg_address_qualifier address = CL_KERNEL_ARG_ADDRESS_PRIVATE;
    bool set = false;
    uint64_t buffer_bytes = 0;  // a buffer argument's size (0 for a null buffer or a scalar)
  };
  template <class T>
  static constexpr const char* opencl_scalar_name() {
    if constexpr (std::is_same_v<T, cl_int>) return "int";
    else if constexpr (std::is_same_v<T, cl_uint>) return "uint";
    else if constexpr (std::is_same_v<T, cl_long>) return "long";
    else if constexpr (std::is_same_v<T, cl_ulong>) return "ulong";
    else if constexpr (std::is_same_v<T, cl_float>) return "float";
    else static_assert(sizeof(T) == 0, "a kernel scalar is cl_int, cl_uint, cl_long, cl_ulong or cl_float");
  }
  // The parameter called `name`; ls::Error when the kernel has none.
  Parameter& parameter(const std::string& name, cl_uint* index);
  OpenClKernel& set_scalar(const std::string& name, const char* host_type, size_t size, const void* value);
  void set_raw(cl_uint index, size_t size, const void* value);
  cl_kernel kernel_ = nullptr;
  std::string name_;
  std::vector<Parameter> parameters_;
};

// The one-line message of a kernel launch (or its run) that returned
// `status`: out of memory or resources (CL_OUT_OF_RESOURCES,
// CL_MEM_OBJECT_ALLOCATION_FAILURE, CL_OUT_OF_HOST_MEMORY) names the kernel's
// buffers and their sizes and what lowers them; anything else names the call.
std::string launch_failure(const OpenClKernel& k, size_t global, cl_int status, const char* call = "clEnqueueNDRangeKernel");

class OpenClContext {
 public:
  // `device_choice`: "" for the default device, an index or a name (see top).
  explicit OpenClContext(const std::string& device_choice = "");
  ~OpenClContext();
  OpenClContext(const OpenClContext&) = delete;
  OpenClContext& operator=(const OpenClContext&) = delete;

  const OpenClDeviceInfo& device() const { return info_; }
  cl_context context() const { return context_; }
  cl_command_queue queue() const { return queue_; }

  // Kernel `name` of the embedded program file `file` ("trace.cl"); the program
  // is built on first use and kept. Throws with the build log on failure.
  OpenClKernel kernel(const std::string& file, const std::string& name);

  // A device buffer of `bytes` (at least 1), `what` naming it in errors; with
  // `host` the buffer is initialised from it. Throws ls::Error before
  // allocating when it exceeds the device's limits.
  OpenClBuffer buffer(size_t bytes, const std::string& what, const void* host = nullptr);
  template <class T>
  OpenClBuffer buffer_from(const std::vector<T>& data, const std::string& what) {
    return buffer(data.size() * sizeof(T), what, data.empty() ? nullptr : data.data());
  }
  // Throws MemoryRefused (common/host_memory.h) when `bytes` in all would not fit the device's global
  // memory, or `largest` bytes in one buffer exceed its max allocation.
  void require_memory(uint64_t bytes, uint64_t largest, const std::string& what) const;

  void write(const OpenClBuffer& b, const void* data, size_t bytes, size_t offset = 0);
  void read(const OpenClBuffer& b, void* data, size_t bytes, size_t offset = 0);
  template <class T>
  std::vector<T> read_vector(const OpenClBuffer& b, size_t count, size_t offset_elements = 0) {
    std::vector<T> out(count);
    if (count) read(b, out.data(), count * sizeof(T), offset_elements * sizeof(T));
    return out;
  }
  void fill_zero(const OpenClBuffer& b);

  // Runs the one-work-item kernel `k(uint* out)` and returns what it wrote:
  // used to ask the device for sizeof of a struct the kernels share.
  cl_uint run_for_value(OpenClKernel& k);

  // The largest power of two up to `cap` that kernel `k` allows as its
  // work-group size on this device.
  size_t group_size(const OpenClKernel& k, size_t cap) const;

  // Enqueue a 1D range of `global` work-items (local size chosen by the
  // runtime when `local` is 0; otherwise `global` is rounded up to a multiple).
  void run(const OpenClKernel& k, size_t global, size_t local = 0);
  // The same, waiting for the kernel; returns its time on the device in ms
  // (the queue's profiling: CL_PROFILING_COMMAND_START to _END).
  double run_timed(const OpenClKernel& k, size_t global, size_t local = 0);
  void finish();

 private:
  cl_program program(const std::string& file);
  OpenClDeviceInfo info_;
  cl_context context_ = nullptr;
  cl_command_queue queue_ = nullptr;
  std::map<std::string, cl_program> programs_;
};

// The kernel source of `file` with its `#include "x.h"` lines replaced by the
// embedded files (each at most once, the headers having include guards), with
// #line directives so build logs name the original files.
std::string expand_embedded_source(const std::string& file);

}  // namespace ls

#endif
