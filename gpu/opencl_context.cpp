// opencl_context.cpp: device choice, error names, program builds, buffers.
#include "opencl_context.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"
#include "common/host_memory.h"
#include "gpu/embedded_sources.h"

namespace ls {
namespace {

// Options for every program: OpenCL C 1.2, correctly rounded float division
// and sqrt (as in C++; the option is only valid where the device reports
// CL_FP_CORRECTLY_ROUNDED_DIVIDE_SQRT, and the tracer refuses devices without
// it), no fast math (not given: -cl-fast-relaxed-math, -cl-mad-enable,
// -cl-unsafe-math-optimizations). Contraction is switched off by
// `#pragma OPENCL FP_CONTRACT OFF` at the top of every kernel file.
std::string build_options(const OpenClDeviceInfo& d) {
  // -cl-kernel-arg-info: the parameters' names and types, which OpenClKernel
  // sets its arguments by.
  return d.correctly_rounded_sqrt ? "-cl-std=CL1.2 -cl-kernel-arg-info -cl-fp32-correctly-rounded-divide-sqrt"
                                  : "-cl-std=CL1.2 -cl-kernel-arg-info";
}

std::string device_string(cl_device_id d, cl_device_info what) {
  size_t size = 0;
  cl_check(clGetDeviceInfo(d, what, 0, nullptr, &size), "clGetDeviceInfo");
  std::string s(size, '\0');
  cl_check(clGetDeviceInfo(d, what, size, s.data(), nullptr), "clGetDeviceInfo");
  while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
  return s;
}

template <class T>
T device_value(cl_device_id d, cl_device_info what) {
  T value{};
  cl_check(clGetDeviceInfo(d, what, sizeof(T), &value, nullptr), "clGetDeviceInfo");
  return value;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string type_name(cl_device_type t) {
  if (t & CL_DEVICE_TYPE_GPU) return "GPU";
  if (t & CL_DEVICE_TYPE_CPU) return "CPU";
  if (t & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
  return "other";
}

const EmbeddedSource* find_embedded(const std::string& name) {
  size_t count = 0;
  const EmbeddedSource* table = embedded_sources(count);
  for (size_t i = 0; i < count; ++i)
    if (name == table[i].name) return &table[i];
  return nullptr;
}

void expand_into(const std::string& file, std::set<std::string>& included, std::ostringstream& out) {
  const EmbeddedSource* src = find_embedded(file);
  if (!src) throw Error("OpenCL: kernel source '" + file + "' is not embedded in this binary");
  included.insert(file);
  static const std::regex include_line(R"(^\s*#\s*include\s*"([^"]+)\"\s*$)");
  std::istringstream in(std::string(src->text, src->size));
  std::string line;
  int number = 0;
  out << "#line 1 \"" << file << "\"\n";
  while (std::getline(in, line)) {
    ++number;
    std::smatch m;
    if (std::regex_match(line, m, include_line)) {
      std::string name = m[1];
      const size_t slash = name.find_last_of('/');
      if (slash != std::string::npos) name = name.substr(slash + 1);
      if (!included.count(name)) expand_into(name, included, out);
      out << "#line " << number + 1 << " \"" << file << "\"\n";
      continue;
    }
    out << line << "\n";
  }
}

}  // namespace

std::string opencl_error_name(cl_int status) {
  switch (status) {
#define LS_CL_ERROR(name) \
  case name:              \
    return #name;
    LS_CL_ERROR(CL_SUCCESS)
    LS_CL_ERROR(CL_DEVICE_NOT_FOUND)
    LS_CL_ERROR(CL_DEVICE_NOT_AVAILABLE)
    LS_CL_ERROR(CL_COMPILER_NOT_AVAILABLE)
    LS_CL_ERROR(CL_MEM_OBJECT_ALLOCATION_FAILURE)
    LS_CL_ERROR(CL_OUT_OF_RESOURCES)
    LS_CL_ERROR(CL_OUT_OF_HOST_MEMORY)
    LS_CL_ERROR(CL_PROFILING_INFO_NOT_AVAILABLE)
    LS_CL_ERROR(CL_MEM_COPY_OVERLAP)
    LS_CL_ERROR(CL_IMAGE_FORMAT_MISMATCH)
    LS_CL_ERROR(CL_IMAGE_FORMAT_NOT_SUPPORTED)
    LS_CL_ERROR(CL_BUILD_PROGRAM_FAILURE)
    LS_CL_ERROR(CL_MAP_FAILURE)
    LS_CL_ERROR(CL_MISALIGNED_SUB_BUFFER_OFFSET)
    LS_CL_ERROR(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST)
    LS_CL_ERROR(CL_COMPILE_PROGRAM_FAILURE)
    LS_CL_ERROR(CL_LINKER_NOT_AVAILABLE)
    LS_CL_ERROR(CL_LINK_PROGRAM_FAILURE)
    LS_CL_ERROR(CL_DEVICE_PARTITION_FAILED)
    LS_CL_ERROR(CL_KERNEL_ARG_INFO_NOT_AVAILABLE)
    LS_CL_ERROR(CL_INVALID_VALUE)
    LS_CL_ERROR(CL_INVALID_DEVICE_TYPE)
    LS_CL_ERROR(CL_INVALID_PLATFORM)
    LS_CL_ERROR(CL_INVALID_DEVICE)
    LS_CL_ERROR(CL_INVALID_CONTEXT)
    LS_CL_ERROR(CL_INVALID_QUEUE_PROPERTIES)
    LS_CL_ERROR(CL_INVALID_COMMAND_QUEUE)
    LS_CL_ERROR(CL_INVALID_HOST_PTR)
    LS_CL_ERROR(CL_INVALID_MEM_OBJECT)
    LS_CL_ERROR(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR)
    LS_CL_ERROR(CL_INVALID_IMAGE_SIZE)
    LS_CL_ERROR(CL_INVALID_SAMPLER)
    LS_CL_ERROR(CL_INVALID_BINARY)
    LS_CL_ERROR(CL_INVALID_BUILD_OPTIONS)
    LS_CL_ERROR(CL_INVALID_PROGRAM)
    LS_CL_ERROR(CL_INVALID_PROGRAM_EXECUTABLE)
    LS_CL_ERROR(CL_INVALID_KERNEL_NAME)
    LS_CL_ERROR(CL_INVALID_KERNEL_DEFINITION)
    LS_CL_ERROR(CL_INVALID_KERNEL)
    LS_CL_ERROR(CL_INVALID_ARG_INDEX)
    LS_CL_ERROR(CL_INVALID_ARG_VALUE)
    LS_CL_ERROR(CL_INVALID_ARG_SIZE)
    LS_CL_ERROR(CL_INVALID_KERNEL_ARGS)
    LS_CL_ERROR(CL_INVALID_WORK_DIMENSION)
    LS_CL_ERROR(CL_INVALID_WORK_GROUP_SIZE)
    LS_CL_ERROR(CL_INVALID_WORK_ITEM_SIZE)
    LS_CL_ERROR(CL_INVALID_GLOBAL_OFFSET)
    LS_CL_ERROR(CL_INVALID_EVENT_WAIT_LIST)
    LS_CL_ERROR(CL_INVALID_EVENT)
    LS_CL_ERROR(CL_INVALID_OPERATION)
    LS_CL_ERROR(CL_INVALID_GL_OBJECT)
    LS_CL_ERROR(CL_INVALID_BUFFER_SIZE)
    LS_CL_ERROR(CL_INVALID_MIP_LEVEL)
    LS_CL_ERROR(CL_INVALID_GLOBAL_WORK_SIZE)
    LS_CL_ERROR(CL_INVALID_PROPERTY)
    LS_CL_ERROR(CL_INVALID_IMAGE_DESCRIPTOR)
    LS_CL_ERROR(CL_INVALID_COMPILER_OPTIONS)
    LS_CL_ERROR(CL_INVALID_LINKER_OPTIONS)
    LS_CL_ERROR(CL_INVALID_DEVICE_PARTITION_COUNT)
#undef LS_CL_ERROR
    case -1001:
      return "CL_PLATFORM_NOT_FOUND_KHR";
    default:
      return fmt::format("OpenCL error {}", status);
  }
}

void cl_check(cl_int status, const std::string& what) {
  if (status != CL_SUCCESS) throw Error("OpenCL: " + what + " failed: " + opencl_error_name(status));
}

std::vector<OpenClDeviceInfo> list_opencl_devices() {
  std::vector<OpenClDeviceInfo> out;
  cl_uint platform_count = 0;
  const cl_int status = clGetPlatformIDs(0, nullptr, &platform_count);
  if (status == -1001 /* CL_PLATFORM_NOT_FOUND_KHR */ || platform_count == 0) return out;
  cl_check(status, "clGetPlatformIDs");
  std::vector<cl_platform_id> platforms(platform_count);
  cl_check(clGetPlatformIDs(platform_count, platforms.data(), nullptr), "clGetPlatformIDs");
  for (cl_platform_id p : platforms) {
    size_t size = 0;
    cl_check(clGetPlatformInfo(p, CL_PLATFORM_NAME, 0, nullptr, &size), "clGetPlatformInfo");
    std::string platform_name(size, '\0');
    cl_check(clGetPlatformInfo(p, CL_PLATFORM_NAME, size, platform_name.data(), nullptr), "clGetPlatformInfo");
    while (!platform_name.empty() && platform_name.back() == '\0') platform_name.pop_back();
    cl_uint device_count = 0;
    const cl_int ds = clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 0, nullptr, &device_count);
    if (ds == CL_DEVICE_NOT_FOUND || device_count == 0) continue;
    cl_check(ds, "clGetDeviceIDs");
    std::vector<cl_device_id> devices(device_count);
    cl_check(clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, device_count, devices.data(), nullptr), "clGetDeviceIDs");
    for (cl_device_id d : devices) {
      OpenClDeviceInfo info;
      info.index = static_cast<int>(out.size());
      info.platform = p;
      info.device = d;
      info.platform_name = platform_name;
      info.name = device_string(d, CL_DEVICE_NAME);
      info.version = device_string(d, CL_DEVICE_VERSION);
      info.driver = device_string(d, CL_DRIVER_VERSION);
      info.type = type_name(device_value<cl_device_type>(d, CL_DEVICE_TYPE));
      info.global_memory = device_value<cl_ulong>(d, CL_DEVICE_GLOBAL_MEM_SIZE);
      info.max_alloc = device_value<cl_ulong>(d, CL_DEVICE_MAX_MEM_ALLOC_SIZE);
      info.compute_units = device_value<cl_uint>(d, CL_DEVICE_MAX_COMPUTE_UNITS);
      const std::string extensions = " " + device_string(d, CL_DEVICE_EXTENSIONS) + " ";
      info.fp64 = extensions.find(" cl_khr_fp64 ") != std::string::npos &&
                  device_value<cl_device_fp_config>(d, CL_DEVICE_DOUBLE_FP_CONFIG) != 0;
      info.correctly_rounded_sqrt =
          (device_value<cl_device_fp_config>(d, CL_DEVICE_SINGLE_FP_CONFIG) & CL_FP_CORRECTLY_ROUNDED_DIVIDE_SQRT) != 0;
      out.push_back(info);
    }
  }
  return out;
}

OpenClBuffer& OpenClBuffer::operator=(OpenClBuffer&& other) noexcept {
  if (this != &other) {
    if (mem_) clReleaseMemObject(mem_);
    mem_ = other.mem_;
    bytes_ = other.bytes_;
    other.mem_ = nullptr;
    other.bytes_ = 0;
  }
  return *this;
}

OpenClBuffer::~OpenClBuffer() {
  if (mem_) clReleaseMemObject(mem_);
}

OpenClKernel::OpenClKernel(cl_kernel kernel, std::string name) : kernel_(kernel), name_(std::move(name)) {
  // The kernel's parameters as its source declares them.
  cl_uint count = 0;
  cl_check(clGetKernelInfo(kernel_, CL_KERNEL_NUM_ARGS, sizeof(count), &count, nullptr),
           "clGetKernelInfo(" + name_ + ", CL_KERNEL_NUM_ARGS)");
  auto text = [&](cl_uint index, cl_kernel_arg_info what) {
    size_t size = 0;
    cl_check(clGetKernelArgInfo(kernel_, index, what, 0, nullptr, &size), "clGetKernelArgInfo(" + name_ + ")");
    std::string value(size, '\0');
    cl_check(clGetKernelArgInfo(kernel_, index, what, size, value.data(), nullptr), "clGetKernelArgInfo(" + name_ + ")");
    value.resize(std::strlen(value.c_str()));
    return value;
  };
  parameters_.resize(count);
  for (cl_uint i = 0; i < count; ++i) {
    Parameter& p = parameters_[i];
    p.name = text(i, CL_KERNEL_ARG_NAME);
    p.type = text(i, CL_KERNEL_ARG_TYPE_NAME);
    cl_check(clGetKernelArgInfo(kernel_, i, CL_KERNEL_ARG_ADDRESS_QUALIFIER, sizeof(p.address), &p.address, nullptr),
             "clGetKernelArgInfo(" + name_ + ")");
  }
}

OpenClKernel& OpenClKernel::operator=(OpenClKernel&& other) noexcept {
  if (this != &other) {
    if (kernel_) clReleaseKernel(kernel_);
    kernel_ = other.kernel_;
    name_ = std::move(other.name_);
    parameters_ = std::move(other.parameters_);
    other.kernel_ = nullptr;
  }
  return *this;
}

OpenClKernel::~OpenClKernel() {
  if (kernel_) clReleaseKernel(kernel_);
}

OpenClKernel::Parameter& OpenClKernel::parameter(const std::string& name, cl_uint* index) {
  for (cl_uint i = 0; i < parameters_.size(); ++i)
    if (parameters_[i].name == name) {
      *index = i;
      return parameters_[i];
    }
  throw Error(fmt::format("OpenCL kernel {} has no parameter '{}'", name_, name));
}

OpenClKernel& OpenClKernel::arg(const std::string& name, const OpenClBuffer& b) {
  cl_uint index = 0;
  Parameter& p = parameter(name, &index);
  if (p.address != CL_KERNEL_ARG_ADDRESS_GLOBAL && p.address != CL_KERNEL_ARG_ADDRESS_CONSTANT)
    throw Error(fmt::format("OpenCL kernel {}: parameter '{}' ({}) is not a __global or __constant buffer", name_, name,
                            p.type));
  cl_mem m = b.get();
  set_raw(index, sizeof(cl_mem), &m);
  p.set = true;
  p.buffer_bytes = m ? b.bytes() : 0;
  return *this;
}

std::string OpenClKernel::buffer_sizes() const {
  std::vector<const Parameter*> buffers;
  for (const Parameter& p : parameters_)
    if (p.buffer_bytes) buffers.push_back(&p);
  std::stable_sort(buffers.begin(), buffers.end(),
                   [](const Parameter* a, const Parameter* b) { return a->buffer_bytes > b->buffer_bytes; });
  std::string text;
  for (const Parameter* p : buffers)
    text += fmt::format("{}{} {:.2f} MiB", text.empty() ? "" : ", ", p->name, static_cast<double>(p->buffer_bytes) / (1 << 20));
  return text.empty() ? "none" : text;
}

std::string launch_failure(const OpenClKernel& k, size_t global, cl_int status, const char* call) {
  if (status == CL_OUT_OF_RESOURCES || status == CL_MEM_OBJECT_ALLOCATION_FAILURE || status == CL_OUT_OF_HOST_MEMORY)
    return fmt::format("OpenCL: kernel {} ({} work-items) failed: {}; its buffers: {}; use a coarser --grid, "
                       "fewer --patches or a smaller --size",
                       k.name(), global, opencl_error_name(status), k.buffer_sizes());
  return fmt::format("OpenCL: {}({}, {} work-items) failed: {}", call, k.name(), global, opencl_error_name(status));
}

namespace {

void check_launch(cl_int status, const OpenClKernel& k, size_t global, const char* call = "clEnqueueNDRangeKernel") {
  if (status != CL_SUCCESS) throw Error(launch_failure(k, global, status, call));
}

}  // namespace

OpenClKernel& OpenClKernel::arg(const std::string& name, LocalBytes l) {
  cl_uint index = 0;
  Parameter& p = parameter(name, &index);
  if (p.address != CL_KERNEL_ARG_ADDRESS_LOCAL)
    throw Error(fmt::format("OpenCL kernel {}: parameter '{}' ({}) is not __local", name_, name, p.type));
  set_raw(index, l.bytes, nullptr);
  p.set = true;
  return *this;
}

OpenClKernel& OpenClKernel::set_scalar(const std::string& name, const char* host_type, size_t size, const void* value) {
  cl_uint index = 0;
  Parameter& p = parameter(name, &index);
  if (p.address != CL_KERNEL_ARG_ADDRESS_PRIVATE || p.type != host_type)
    throw Error(fmt::format("OpenCL kernel {}: parameter '{}' is {}, not the host's {}", name_, name, p.type, host_type));
  set_raw(index, size, value);
  p.set = true;
  return *this;
}

void OpenClKernel::require_all_set() const {
  for (const Parameter& p : parameters_)
    if (!p.set) throw Error(fmt::format("OpenCL kernel {}: parameter '{}' was not set", name_, p.name));
}

void OpenClKernel::set_raw(cl_uint index, size_t size, const void* value) {
  cl_check(clSetKernelArg(kernel_, index, size, value), fmt::format("clSetKernelArg({}, {})", name_, parameters_[index].name));
}

std::string expand_embedded_source(const std::string& file) {
  std::set<std::string> included;
  std::ostringstream out;
  expand_into(file, included, out);
  return out.str();
}

const OpenClDeviceInfo& choose_opencl_device(const std::vector<OpenClDeviceInfo>& devices, const std::string& choice) {
  if (devices.empty())
    throw Error("no OpenCL platform or device found (install an OpenCL driver, e.g. the Debian package pocl-opencl-icd)");
  const OpenClDeviceInfo* pick = nullptr;
  if (choice.empty()) {
    for (const auto& d : devices)
      if (!pick && d.type == "GPU") pick = &d;
    for (const auto& d : devices)
      if (!pick && d.type == "CPU") pick = &d;
    if (!pick) pick = &devices.front();
  } else if (choice.size() < 9 && std::all_of(choice.begin(), choice.end(), [](unsigned char c) { return std::isdigit(c); })) {
    const size_t index = std::stoul(choice);
    if (index >= devices.size())
      throw Error(fmt::format("--device {}: there are only {} OpenCL devices (see 'linespace devices')", choice,
                              devices.size()));
    pick = &devices[index];
  } else {
    for (const auto& d : devices)
      if (!pick && (lower(d.name).find(lower(choice)) != std::string::npos ||
                    lower(d.platform_name).find(lower(choice)) != std::string::npos))
        pick = &d;
    if (!pick) throw Error("--device '" + choice + "': no OpenCL device has that name (see 'linespace devices')");
  }
  return *pick;
}

OpenClContext::OpenClContext(const std::string& choice) {
  const std::vector<OpenClDeviceInfo> devices = list_opencl_devices();
  const OpenClDeviceInfo* pick = &choose_opencl_device(devices, choice);
  info_ = *pick;
  // The device's memory as every check and budget of this context sees it (--max-device-memory).
  if (const uint64_t limit = device_memory_limit(); limit && (limit < info_.global_memory || limit < info_.max_alloc)) {
    info_.global_memory = std::min(info_.global_memory, limit);
    info_.max_alloc = std::min(info_.max_alloc, limit);
    info_.memory_lowered = true;
  }
  cl_int status = CL_SUCCESS;
  const cl_context_properties properties[] = {CL_CONTEXT_PLATFORM,
                                              reinterpret_cast<cl_context_properties>(info_.platform), 0};
  context_ = clCreateContext(properties, 1, &info_.device, nullptr, nullptr, &status);
  cl_check(status, "clCreateContext(" + info_.name + ")");
  // Profiling on: kernels run through run_timed report their device time.
  queue_ = clCreateCommandQueue(context_, info_.device, CL_QUEUE_PROFILING_ENABLE, &status);
  if (status != CL_SUCCESS) {
    clReleaseContext(context_);
    cl_check(status, "clCreateCommandQueue(" + info_.name + ")");
  }
}

OpenClContext::~OpenClContext() {
  // Nothing may still run once the context goes: a kernel left queued while
  // the process exits crashed PoCL (its compiler torn down under it).
  if (queue_) clFinish(queue_);
  for (auto& [file, program] : programs_) clReleaseProgram(program);
  if (queue_) clReleaseCommandQueue(queue_);
  if (context_) clReleaseContext(context_);
}

cl_program OpenClContext::program(const std::string& file) {
  auto it = programs_.find(file);
  if (it != programs_.end()) return it->second;
  const std::string source = expand_embedded_source(file);
  const char* text = source.c_str();
  const size_t length = source.size();
  cl_int status = CL_SUCCESS;
  cl_program program = clCreateProgramWithSource(context_, 1, &text, &length, &status);
  cl_check(status, "clCreateProgramWithSource(" + file + ")");
  status = clBuildProgram(program, 1, &info_.device, build_options(info_).c_str(), nullptr, nullptr);
  if (status != CL_SUCCESS) {
    size_t size = 0;
    clGetProgramBuildInfo(program, info_.device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &size);
    std::string log(size, '\0');
    clGetProgramBuildInfo(program, info_.device, CL_PROGRAM_BUILD_LOG, size, log.data(), nullptr);
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    clReleaseProgram(program);
    throw Error("OpenCL: building kernel file " + file + " for " + info_.name + " failed: " +
                opencl_error_name(status) + "; build log:\n" + log);
  }
  programs_[file] = program;
  return program;
}

OpenClKernel OpenClContext::kernel(const std::string& file, const std::string& name) {
  cl_int status = CL_SUCCESS;
  cl_kernel k = clCreateKernel(program(file), name.c_str(), &status);
  cl_check(status, "clCreateKernel(" + file + ": " + name + ")");
  return OpenClKernel(k, name);
}

cl_uint OpenClContext::run_for_value(OpenClKernel& k) {
  const OpenClBuffer out = buffer(sizeof(cl_uint), k.name() + " result");
  k.arg("out", out);
  run(k, 1);
  cl_uint value = 0;
  read(out, &value, sizeof value);
  return value;
}

size_t OpenClContext::group_size(const OpenClKernel& k, size_t cap) const {
  size_t allowed = 0;
  cl_check(clGetKernelWorkGroupInfo(k.get(), info_.device, CL_KERNEL_WORK_GROUP_SIZE, sizeof(allowed), &allowed, nullptr),
           "clGetKernelWorkGroupInfo(" + k.name() + ")");
  size_t size = 1;
  while (size * 2 <= std::min(allowed, cap)) size *= 2;
  return size;
}

void OpenClContext::require_memory(uint64_t bytes, uint64_t largest, const std::string& what) const {
  // Where the device's figures come from: its own report, or --max-device-memory below it.
  auto source = [&](const char* name, uint64_t value) {
    return info_.memory_lowered ? fmt::format("{} lowered to {} bytes by --max-device-memory", name, value)
                                : fmt::format("{} = {} bytes", name, value);
  };
  if (largest > info_.max_alloc)
    throw MemoryRefused(fmt::format("OpenCL device {}: {} needs a buffer of {} bytes, more than its largest allocation "
                                    "({}); use a coarser grid or fewer patches",
                                    info_.name, what, largest, source("CL_DEVICE_MAX_MEM_ALLOC_SIZE", info_.max_alloc)),
                        largest, info_.max_alloc);
  if (bytes > info_.global_memory)
    throw MemoryRefused(fmt::format("OpenCL device {}: {} needs {} bytes of device memory, more than it has "
                                    "({}); use a coarser grid or fewer patches",
                                    info_.name, what, bytes, source("CL_DEVICE_GLOBAL_MEM_SIZE", info_.global_memory)),
                        bytes, info_.global_memory);
}

OpenClBuffer OpenClContext::buffer(size_t bytes, const std::string& what, const void* host) {
  const size_t size = (std::max<size_t>(bytes, 8) + 7) / 8 * 8;  // whole words for fill_zero
  require_memory(size, size, "buffer " + what);
  cl_int status = CL_SUCCESS;
  cl_mem mem = clCreateBuffer(context_, CL_MEM_READ_WRITE, size, nullptr, &status);
  cl_check(status, fmt::format("clCreateBuffer({}, {} bytes)", what, size));
  OpenClBuffer buffer(mem, size);
  // Copy exactly `bytes` from the host: the buffer is rounded up to whole
  // words, the host data is not (CL_MEM_COPY_HOST_PTR would read past its end).
  if (host && bytes) write(buffer, host, bytes);
  return buffer;
}

void OpenClContext::write(const OpenClBuffer& b, const void* data, size_t bytes, size_t offset) {
  if (bytes == 0) return;
  cl_check(clEnqueueWriteBuffer(queue_, b.get(), CL_TRUE, offset, bytes, data, 0, nullptr, nullptr),
           "clEnqueueWriteBuffer");
}

void OpenClContext::read(const OpenClBuffer& b, void* data, size_t bytes, size_t offset) {
  if (bytes == 0) return;
  cl_check(clEnqueueReadBuffer(queue_, b.get(), CL_TRUE, offset, bytes, data, 0, nullptr, nullptr),
           "clEnqueueReadBuffer");
}

void OpenClContext::fill_zero(const OpenClBuffer& b) {
  const cl_uint zero = 0;
  cl_check(clEnqueueFillBuffer(queue_, b.get(), &zero, sizeof(zero), 0, b.bytes(), 0, nullptr, nullptr),
           "clEnqueueFillBuffer");
}

void OpenClContext::run(const OpenClKernel& k, size_t global, size_t local) {
  k.require_all_set();
  if (global == 0) return;
  if (local) global = (global + local - 1) / local * local;
  check_launch(clEnqueueNDRangeKernel(queue_, k.get(), 1, nullptr, &global, local ? &local : nullptr, 0, nullptr, nullptr),
               k, global);
}

double OpenClContext::run_timed(const OpenClKernel& k, size_t global, size_t local) {
  k.require_all_set();
  if (global == 0) return 0.0;
  if (local) global = (global + local - 1) / local * local;
  cl_event done = nullptr;
  check_launch(clEnqueueNDRangeKernel(queue_, k.get(), 1, nullptr, &global, local ? &local : nullptr, 0, nullptr, &done),
               k, global);
  // The kernel's start and end on the device, in nanoseconds.
  cl_ulong start = 0, end = 0;
  cl_int status = clWaitForEvents(1, &done);
  if (status == CL_SUCCESS)
    status = clGetEventProfilingInfo(done, CL_PROFILING_COMMAND_START, sizeof(start), &start, nullptr);
  if (status == CL_SUCCESS)
    status = clGetEventProfilingInfo(done, CL_PROFILING_COMMAND_END, sizeof(end), &end, nullptr);
  clReleaseEvent(done);
  check_launch(status, k, global, "timing kernel");  // the kernel's run (waited for here) may fail too
  return static_cast<double>(end - start) / 1e6;
}

void OpenClContext::finish() { cl_check(clFinish(queue_), "clFinish"); }

}  // namespace ls
