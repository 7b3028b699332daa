#pragma once
// Bytes appended in order and read back by offset, for the records a run keeps
// until its outputs are written (trace lines, poses, object tracks). The newest
// bytes stay in memory; spill() moves them to an anonymous temporary file
// (std::tmpfile, deleted with the Spool), so what a long run holds is bounded by
// how often its owner spills, not by the run's length. If no temporary file can
// be made or written, the bytes stay in memory (correct, only unbounded).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

namespace vh::io {

class Spool {
 public:
  // Spills by itself once more than auto_spill_bytes are in memory
  // (SIZE_MAX: only when spill() is called).
  Spool() = default;
  explicit Spool(std::size_t auto_spill_bytes) : auto_spill_(auto_spill_bytes) {}

  // Returns the offset of the first byte appended.
  std::uint64_t append(const void* data, std::size_t n);
  std::uint64_t append(std::string_view s) { return append(s.data(), s.size()); }
  void spill();

  std::uint64_t size() const { return in_file_ + memory_.size(); }
  std::size_t in_memory() const { return memory_.size(); }
  std::uint64_t in_file() const { return in_file_; }

  // Copies n bytes from offset (offset + n <= size()). Throws
  // std::runtime_error if the temporary file cannot be read.
  void read(std::uint64_t offset, void* out, std::size_t n) const;
  // Calls sink(std::string_view) with every byte in order, a chunk at a time.
  template <class Sink>
  void for_each_chunk(Sink&& sink) const {
    std::string chunk;
    for (std::uint64_t at = 0; at < in_file_;) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, in_file_ - at));
      chunk.resize(n);
      read(at, chunk.data(), n);
      sink(std::string_view(chunk));
      at += n;
    }
    if (!memory_.empty()) sink(std::string_view(memory_));
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::size_t auto_spill_ = SIZE_MAX;
  std::string memory_;           // bytes [in_file_, size())
  std::uint64_t in_file_ = 0;    // bytes [0, in_file_) are in the file
  std::unique_ptr<std::FILE, Closer> file_;
  bool file_failed_ = false;
};

}  // namespace vh::io
