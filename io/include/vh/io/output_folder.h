#pragma once
// Where a run's outputs go (docs/outputs.md, "Writing safely"). Every name
// that becomes an output file name passes file_name_problem, through
// OutputNames; a run writes into a fresh staging folder beside --out and swaps
// it in whole at the end, so --out holds either the previous complete set of
// outputs or the new one, never a mix, and nothing of a failed or killed run.
#include <map>
#include <string>
#include <string_view>

namespace vh::io {

// What is wrong with `name` as the name of one file in the output folder, or
// "" when nothing is: empty, "." or "..", a '/' or '\', a control character
// (bytes 0x00-0x1F and 0x7F), or longer than 255 bytes (NAME_MAX on Linux).
std::string file_name_problem(std::string_view name);

// The file names claimed in one output folder. Two names that differ only in
// ASCII case ("Ava.bvh", "ava.bvh") are one file on a case-insensitive file
// system (a USB stick, macOS) and easily confused on any: the second is refused.
class OutputNames {
 public:
  // "" once claimed, else what is wrong (file_name_problem, or the name
  // already claimed that it collides with).
  std::string claim(const std::string& name);

 private:
  std::map<std::string, std::string> by_lower_;  // lower-case → as claimed
};

// One run's output folder. The constructor checks --out before anything runs
// and creates the staging folder ".vhuman-out-XXXXXX" in --out's parent
// (removing those of killed runs); files go to path(); commit() swaps the
// staging folder in for --out (renameat2 RENAME_EXCHANGE, or rename when --out
// is new). Destroyed uncommitted, it removes the staging folder.
class OutputFolder {
 public:
  // Throws InputError at "--out" for a folder a run must not replace: a link
  // to nothing, or one holding anything a run does not write (only
  // trace.json, scene.glb, sheet.png, *.bvh, *.wav and frames/ may be there). Throws
  // std::runtime_error if the staging folder cannot be made (the parent is not
  // writable, the path is too long).
  explicit OutputFolder(const std::string& out);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where the file `name` (claimed through OutputNames) is written until commit.
  std::string path(std::string_view name) const;
  // Makes the staging folder --out; the previous outputs are removed.
  // Throws std::runtime_error, leaving the previous outputs in place.
  void commit();

 private:
  std::string out_;      // --out with links resolved, absolute
  std::string staging_;  // absolute
  int lock_fd_ = -1;     // holds flock on staging_ while this run lives
  bool committed_ = false;
};

}  // namespace vh::io
