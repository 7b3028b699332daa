#pragma once
// Output files are written atomically: to "<path>.tmp" in the same folder, then
// renamed over path, so a reader never sees a partial file and a failed run
// leaves none behind.
#include <string>
#include <string_view>

namespace vh::io {

// Throws std::runtime_error naming the path if the file cannot be written.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Creates the folder (and its parents) if missing; throws std::runtime_error.
void ensure_directory(const std::string& path);

}  // namespace vh::io
