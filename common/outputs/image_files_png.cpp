// image_files_png.cpp: write_image and read_image for a build without
// OpenImageIO (the GPU bundle, CMakeLists.txt's linespace_bundle): PNG files
// from png_encoder.h, and no reading at all.
#include <cctype>
#include <filesystem>

#include "common/error.h"
#include "common/outputs/output_files.h"
#include "common/outputs/png_encoder.h"

namespace ls {

void write_image(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".png")
    throw Error("cannot write image '" + path + "': this build writes PNG only (it has no OpenImageIO)");
  write_bytes(path, encode_png(width, height, rgb));
}

std::vector<uint8_t> read_image(const std::string& path, int&, int&) {
  throw Error("cannot read image '" + path + "': this build reads no images (it has no OpenImageIO)");
}

}  // namespace ls
