// output_files.h: images, id maps and JSON written whole or not at all.
//
// Every output is written to a temporary file beside its destination and
// renamed into place once complete, so a failure never leaves a partial or
// corrupt file behind. Problems throw ls::Error naming the path.
#ifndef LINESPACE_OUTPUT_FILES_H
#define LINESPACE_OUTPUT_FILES_H

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ls {

// 8-bit RGB image, row-major from the top-left; the format follows the
// extension (PNG, or anything else OpenImageIO writes). A build without
// OpenImageIO (the GPU bundle, CMakeLists.txt) writes PNG only and reads none.
void write_image(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);

// Read an 8-bit RGB image (for comparisons); throws on unreadable files.
std::vector<uint8_t> read_image(const std::string& path, int& width, int& height);

// One little-endian uint32 per pixel.
void write_ids(const std::string& path, const std::vector<uint32_t>& ids);
std::vector<uint32_t> read_ids(const std::string& path);

// Raw bytes, written whole or not at all.
void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes);
void write_text(const std::string& path, const std::string& text);

// Write `path` through `fill(temporary)`, a file beside it that is renamed onto
// `path` once `fill` returns (and removed if it throws).
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& fill);

}  // namespace ls

#endif
