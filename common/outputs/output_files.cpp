// output_files.cpp: whole-or-nothing writers and the matching readers (images:
// image_files_oiio.cpp, or image_files_png.cpp where OpenImageIO is left out).
#include "common/outputs/output_files.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include <unistd.h>

#include "common/error.h"

namespace ls {
namespace {

namespace fs = std::filesystem;

void write_stream(const std::string& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot open '" + path + "' for writing");
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw Error("could not write '" + path + "' completely");
}

}  // namespace

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& fill) {
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) throw Error("cannot write '" + path + "': folder '" + folder.string() + "' does not exist");
  const fs::path temporary = folder / (".tmp-" + target.filename().string());
  try {
    fill(temporary.string());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw Error("cannot write '" + path + "': " + ec.message());
  }
}

StagedFolder::StagedFolder(const std::string& folder, const std::function<bool(const std::string&)>& may_replace,
                           const std::string& refusal, const std::string& option) {
  fs::path target = fs::absolute(folder).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "DIR/" is DIR
  folder_ = target.string();
  // DIR is replaced as a whole: it may not be the current folder or hold it.
  const std::string here = fs::current_path().lexically_normal().string() + "/";
  if (here.rfind(folder_ + "/", 0) == 0 || folder_ == "/")
    throw Error("cannot write output folder '" + folder + "': it is or holds the current folder; choose another " + option);
  if (fs::exists(target) && !may_replace(folder_))
    throw Error("'" + folder + "' exists and " + refusal + ": choose another " + option);
  const fs::path staging = target.parent_path() / (target.filename().string() + ".partial-" + std::to_string(::getpid()));
  staging_ = staging.string();
  std::error_code ec;
  fs::remove_all(staging, ec);
  fs::create_directories(staging, ec);
  if (!fs::is_directory(staging))
    throw Error("cannot create output folder '" + folder + "'" + (ec ? ": " + ec.message() : ""));
}

StagedFolder::~StagedFolder() {
  std::error_code ignored;
  if (!committed_) fs::remove_all(staging_, ignored);
}

void StagedFolder::commit() {
  std::error_code ec;
  if (fs::exists(folder_)) fs::remove_all(folder_, ec);
  if (!ec) fs::rename(staging_, folder_, ec);
  if (ec) throw Error("cannot put output folder '" + folder_ + "' in place: " + ec.message());
  committed_ = true;
}

bool holds_only(const std::string& folder, const std::vector<std::string>& names, bool with_subfolders) {
  // Is `file` one of `names`: its exact name, or its extension as "*.ext"?
  auto named = [&names](const std::string& file) {
    for (const std::string& name : names) {
      const bool by_extension = name.size() > 1 && name[0] == '*';
      if (by_extension ? fs::path(file).extension() == name.substr(1) : file == name) return true;
    }
    return false;
  };
  return holds_only(folder, named, with_subfolders);
}

bool holds_only(const std::string& folder, const std::function<bool(const std::string&)>& is_output_name,
                bool with_subfolders) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return false;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_directory(ec)) {
      if (!with_subfolders) return false;
      continue;
    }
    if (!it->is_regular_file(ec) || !is_output_name(it->path().filename().string())) return false;
  }
  return !ec;
}

void write_ids(const std::string& path, const std::vector<uint32_t>& ids) {
  std::vector<uint8_t> bytes(4 * ids.size());
  for (size_t i = 0; i < ids.size(); ++i)
    for (int b = 0; b < 4; ++b) bytes[4 * i + b] = static_cast<unsigned char>(ids[i] >> (8 * b));
  write_bytes(path, bytes);
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  write_atomically(path, [&](const std::string& tmp) { write_stream(tmp, bytes.data(), bytes.size()); });
}

std::vector<uint32_t> read_ids(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open id file '" + path + "'");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() % 4 != 0) throw Error("id file '" + path + "' is not a whole number of uint32 values");
  std::vector<uint32_t> ids(bytes.size() / 4);
  for (size_t i = 0; i < ids.size(); ++i)
    ids[i] = bytes[4 * i] | (bytes[4 * i + 1] << 8) | (bytes[4 * i + 2] << 16) | (static_cast<uint32_t>(bytes[4 * i + 3]) << 24);
  return ids;
}

void write_text(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& tmp) { write_stream(tmp, text.data(), text.size()); });
}

}  // namespace ls
