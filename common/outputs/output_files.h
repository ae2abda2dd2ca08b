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

// A folder written whole or not at all (dump -o, explain -o, report -o,
// accuracy --images, play's frames). Its files go into
// DIR.partial-PID beside DIR; commit() moves that onto DIR (an earlier DIR out,
// the new one in), and a StagedFolder gone without commit() removes it. So a
// run that fails never leaves a DIR, and a killed one at most its .partial-PID
// folder, never a DIR that looks complete. An existing DIR is replaced only if
// `may_replace(DIR)` says it is an earlier output of the same command; else the
// constructor refuses, before any work: "'DIR' exists and <refusal>: choose
// another <option>".
class StagedFolder {
 public:
  StagedFolder(const std::string& folder, const std::function<bool(const std::string&)>& may_replace,
               const std::string& refusal, const std::string& option = "-o DIR");
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where the files go until commit().
  const std::string& path() const { return staging_; }
  // Move the staged folder onto DIR.
  void commit();

 private:
  std::string folder_, staging_;
  bool committed_ = false;
};

// Does `folder` hold only files named by `names` (an exact file name, or
// "*.ext" for any file with that extension), in subfolders too when
// `with_subfolders`? The test of "an earlier output of this command" that a
// StagedFolder may replace. An empty folder holds only such files; a path that
// is no folder does not.
bool holds_only(const std::string& folder, const std::vector<std::string>& names, bool with_subfolders = false);
// The same with the test of a file's name (not its path) given.
bool holds_only(const std::string& folder, const std::function<bool(const std::string&)>& is_output_name,
                bool with_subfolders = false);

}  // namespace ls

#endif
