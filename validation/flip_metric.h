// flip_metric.h: NVIDIA FLIP (Andersson et al. 2020, the image-difference
// metric of rendering research) of an 8-bit image against the truth.
//
// FLIP comes from the `flip` command line tool of PyPI's flip-evaluator
// (`bash build.sh` installs version 1.7 into build/venv). LDR-FLIP with its
// default viewing conditions (0.7 m from a 0.7 m wide 4K display: 67 pixels
// per degree) gives each pixel an error in [0, 1]; its mean is the score, 0
// exactly for identical images. The tool prints the mean to 6 decimals.
#ifndef LINESPACE_VALIDATION_FLIP_METRIC_H
#define LINESPACE_VALIDATION_FLIP_METRIC_H

#include <cstdint>
#include <string>
#include <vector>

namespace ls {

// The flip program: $LINESPACE_FLIP when set, else the build's venv/bin/flip.
std::string flip_program();

// Whether flip_program() names an executable file.
bool flip_available();

// Mean FLIP of `test` against `reference` (8-bit RGB, width x height, row-major
// from the top-left). The two images go to a temporary folder, removed
// afterwards. When `error_map` is not empty, FLIP's magma error map is written
// there (PNG). Throws ls::Error, with FLIP's message, when FLIP fails.
double mean_flip(int width, int height, const std::vector<uint8_t>& reference, const std::vector<uint8_t>& test,
                 const std::string& error_map = "");

}  // namespace ls

#endif
