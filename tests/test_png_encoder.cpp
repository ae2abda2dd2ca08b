// test_png_encoder.cpp: the GPU bundle's PNG writer (common/outputs/png_encoder.h)
// gives files that OpenImageIO reads back as the same pixels.
#include <filesystem>
#include <random>

#include <catch2/catch.hpp>

#include "common/error.h"
#include "common/outputs/output_files.h"
#include "common/outputs/png_encoder.h"

namespace fs = std::filesystem;

TEST_CASE("encode_png writes PNG files that OpenImageIO reads back pixel for pixel", "[png]") {
  const fs::path dir = fs::temp_directory_path() / "linespace_test_png";
  fs::create_directories(dir);
  std::mt19937 random(7);
  // Sizes of one pixel, one row, one column and an odd rectangle; random bytes
  // (incompressible) and a flat colour (compressible).
  for (auto [width, height] : {std::pair{1, 1}, std::pair{17, 1}, std::pair{1, 9}, std::pair{31, 23}}) {
    for (bool flat : {false, true}) {
      std::vector<uint8_t> rgb(static_cast<size_t>(width) * height * 3);
      for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = flat ? static_cast<uint8_t>(40 + i % 3) : random() & 0xff;
      const fs::path path = dir / ("image_" + std::to_string(width) + "x" + std::to_string(height) + ".png");
      ls::write_bytes(path.string(), ls::encode_png(width, height, rgb));
      int w = 0, h = 0;
      const std::vector<uint8_t> back = ls::read_image(path.string(), w, h);
      INFO(width << " x " << height << (flat ? " flat" : " random"));
      CHECK(w == width);
      CHECK(h == height);
      CHECK(back == rgb);
    }
  }
  // The same pixels give the same bytes.
  const std::vector<uint8_t> rgb(12 * 5 * 3, 200);
  CHECK(ls::encode_png(12, 5, rgb) == ls::encode_png(12, 5, rgb));
  // A buffer of the wrong size is refused.
  CHECK_THROWS_AS(ls::encode_png(4, 4, std::vector<uint8_t>(47)), ls::Error);
  CHECK_THROWS_AS(ls::encode_png(0, 4, std::vector<uint8_t>()), ls::Error);
  fs::remove_all(dir);
}
