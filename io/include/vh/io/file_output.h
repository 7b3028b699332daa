#pragma once
// Output files are written atomically: to "<path>.tmp" in the same folder,
// created exclusively (never a file or link already there), then renamed over
// path, so a reader never sees a partial file and a failed write leaves none
// behind. A run's outputs as a set: output_folder.h.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace vh::io {

// Throws std::runtime_error naming the path if the file cannot be written,
// also when "<path>.tmp" already exists.
void write_file_atomic(const std::string& path, std::string_view bytes);

// A file written in pieces as they are made (a long run's BVH, glb and trace
// are never whole in memory), then committed atomically as write_file_atomic
// does. Sequential writes are gathered into 1 MiB before they reach the file;
// write_at places bytes at an offset (the glb's channels, filled block by
// block). Until commit() the file is "<path>.tmp"; an AtomicFile destroyed
// uncommitted (a failed or interrupted write) removes it.
class AtomicFile {
 public:
  // Creates "<path>.tmp" exclusively; throws std::runtime_error naming path.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Appends after the last appended byte. Throws std::runtime_error.
  void write(std::string_view bytes);
  // Writes n bytes at offset, past the appended ones or over them (the file
  // grows as needed; bytes never written read as zero). Throws.
  void write_at(std::uint64_t offset, const void* data, std::size_t n);
  // Flushes, closes and renames over path. Throws std::runtime_error.
  void commit();

 private:
  void flush();
  [[noreturn]] void fail(int err);
  std::string path_, tmp_;
  std::string pending_;    // appended bytes not yet in the file
  std::uint64_t end_ = 0;  // where the next appended byte goes
  int fd_ = -1;
};

// Creates the folder (and its parents) if missing; throws std::runtime_error.
void ensure_directory(const std::string& path);

}  // namespace vh::io
