#pragma once
// Output files are written atomically: to "<path>.tmp" in the same folder,
// created exclusively (never a file or link already there), then renamed over
// path, so a reader never sees a partial file and a failed write leaves none
// behind. A run's outputs as a set: output_folder.h.
#include <string>
#include <string_view>

namespace vh::io {

// Throws std::runtime_error naming the path if the file cannot be written,
// also when "<path>.tmp" already exists.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Creates the folder (and its parents) if missing; throws std::runtime_error.
void ensure_directory(const std::string& path);

}  // namespace vh::io
