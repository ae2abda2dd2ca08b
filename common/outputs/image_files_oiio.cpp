// image_files_oiio.cpp: write_image and read_image through OpenImageIO (the
// full build; a build without it links image_files_png.cpp instead).
#include <algorithm>

#include <OpenImageIO/imageio.h>

#include "common/error.h"
#include "common/outputs/output_files.h"

namespace ls {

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

}  // namespace ls
