// output_files.cpp: whole-or-nothing writers and the matching readers.
#include "output_files.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>

#include "error.h"

namespace ls {
namespace {

namespace fs = std::filesystem;

// Write through `fill(temporary_path)`, then rename onto `path`.
template <class Fill>
void write_atomically(const std::string& path, Fill fill) {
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

void write_stream(const std::string& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot open '" + path + "' for writing");
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw Error("could not write '" + path + "' completely");
}

}  // namespace

void write_image(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw Error("cannot write image '" + path + "': no image format for its extension");
  // The temporary ".tmp-NAME.EXT" keeps the extension, so the format is the same.
  write_atomically(path, [&](const std::string& tmp) {
    const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    if (!out->open(tmp, spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) || !out->close())
      throw Error("cannot write image '" + path + "': " + out->geterror());
  });
}

std::vector<uint8_t> read_image(const std::string& path, int& width, int& height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw Error("cannot read image '" + path + "': " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  std::vector<uint8_t> rgb(static_cast<size_t>(width) * height * 3);
  // Read the first three channels (an alpha channel, if any, is dropped).
  if (!in->read_image(0, 0, 0, std::min(3, spec.nchannels), OIIO::TypeDesc::UINT8, rgb.data(), 3))
    throw Error("cannot read image '" + path + "': " + in->geterror());
  return rgb;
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
