// png_encoder.h: an 8-bit RGB image as the bytes of a PNG file, without
// OpenImageIO (the GPU bundle writes its images with it: gpu/bundle/).
#ifndef LINESPACE_PNG_ENCODER_H
#define LINESPACE_PNG_ENCODER_H

#include <cstdint>
#include <vector>

namespace ls {

// `rgb` holds width * height * 3 bytes, row-major from the top-left. The
// result is a complete PNG file (ISO/IEC 15948): the same pixels give the same
// bytes wherever the same zlib compresses them.
std::vector<uint8_t> encode_png(int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace ls

#endif
