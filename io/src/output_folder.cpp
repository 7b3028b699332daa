#include "vh/io/output_folder.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "vh/base/diagnostic.h"

namespace vh::io {
namespace {

namespace fs = std::filesystem;

// NAME_MAX on Linux file systems, bytes.
constexpr std::size_t kMaxFileName = 255;
// Bytes of a name quoted in a message.
constexpr std::size_t kMaxShown = 40;
// Staging folders are named this and six random characters (mkdtemp).
constexpr std::string_view kStagingPrefix = ".vhuman-out-";

std::string shown(std::string_view s) {
  if (s.size() <= kMaxShown) return std::string(s);
  std::size_t cut = kMaxShown;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return std::string(s.substr(0, cut)) + "...";
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

// The process's umask, without setting it (umask(2) can only swap it, which
// races with other threads creating files).
mode_t current_umask() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::strtol(line.c_str() + 6, nullptr, 8));
  return 022;
}

bool ends_with(std::string_view s, std::string_view end) {
  return s.size() >= end.size() && s.substr(s.size() - end.size()) == end;
}

// What a run writes into --out (docs/outputs.md); `frames` holds PNGs only.
bool is_output(const fs::directory_entry& e) {
  const std::string name = e.path().filename().string();
  std::error_code ec;
  const fs::file_status st = e.symlink_status(ec);
  if (name == "frames" && fs::is_directory(st)) {
    for (const auto& f : fs::directory_iterator(e.path(), ec))
      if (!fs::is_regular_file(f.symlink_status(ec)) || !ends_with(f.path().filename().string(), ".png")) return false;
    return !ec;
  }
  if (!fs::is_regular_file(st)) return false;
  return name == "trace.json" || name == "scene.glb" || name == "sheet.png" || ends_with(name, ".bvh") ||
         ends_with(name, ".wav");
}

// Staging folders whose run has ended without removing them (it was killed):
// a live run holds a lock on its own.
void remove_stale_staging(const fs::path& parent) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    if (e.path().filename().string().rfind(kStagingPrefix, 0) != 0) continue;
    int fd = ::open(e.path().c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) fs::remove_all(e.path(), ec);
    ::close(fd);
  }
}

}  // namespace

std::string file_name_problem(std::string_view name) {
  if (name.empty()) return "an empty file name";
  if (name == "." || name == "..") return "'" + std::string(name) + "' names a folder, not a file";
  for (unsigned char c : name) {
    if (c == '/' || c == '\\') return "'" + shown(name) + "' has a '" + std::string(1, static_cast<char>(c)) +
                                      "': a file name is one name inside the output folder";
    if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      return "the file name has control character " + std::string(hex);
    }
  }
  if (name.size() > kMaxFileName)
    return "'" + shown(name) + "' is " + std::to_string(name.size()) + " bytes long; a file name has at most " +
           std::to_string(kMaxFileName);
  return "";
}

std::string OutputNames::claim(const std::string& name) {
  if (std::string problem = file_name_problem(name); !problem.empty()) return problem;
  auto [it, added] = by_lower_.try_emplace(lower(name), name);
  if (added) return "";
  return "'" + shown(name) + "' and '" + shown(it->second) +
         "' differ only in case, which is one file on some file systems";
}

OutputFolder::OutputFolder(const std::string& out) {
  std::error_code ec;
  const fs::path given(out);
  const fs::file_status link = fs::symlink_status(given, ec);
  fs::path abs;
  if (fs::is_symlink(link) && !fs::exists(given, ec)) {
    throw InputError({"--out"}, "'" + shown(out) + "' is a link to '" + shown(fs::read_symlink(given, ec).string()) +
                                    "', which does not exist; expected a folder (created if missing)");
  } else if (fs::exists(given, ec)) {
    if (!fs::is_directory(given, ec))
      throw InputError({"--out"}, "'" + shown(out) + "' is a file; expected a folder (created if missing)");
    abs = fs::canonical(given, ec);
    if (ec) throw std::runtime_error("cannot use --out " + out + ": " + ec.message());
    for (const auto& e : fs::directory_iterator(abs, ec)) {
      if (is_output(e)) continue;
      throw InputError({"--out"}, "'" + shown(out) + "' holds '" + shown(e.path().filename().string()) +
                                      "', which a run does not write; expected a new or empty folder, or one an "
                                      "earlier run wrote (a run replaces all of it)");
    }
    if (ec) throw std::runtime_error("cannot read --out " + out + ": " + ec.message());
    // Replacing it needs it writable: a read-only, immutable or read-only-
    // mounted folder is refused now, not after the story has run.
    if (::faccessat(AT_FDCWD, abs.c_str(), W_OK, AT_EACCESS) != 0)
      throw InputError({"--out"}, "'" + shown(out) + "' cannot be replaced (" + std::strerror(errno) +
                                      "); expected a folder that can be written");
  } else {
    abs = fs::absolute(given, ec).lexically_normal();
    if (!abs.has_filename()) abs = abs.parent_path();  // "out/"
  }
  if (abs == abs.root_path()) throw InputError({"--out"}, "expected a folder other than '/'");
  const fs::path parent = abs.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create folder " + parent.string() + ": " + ec.message());
  remove_stale_staging(parent);
  std::string tmpl = (parent / (std::string(kStagingPrefix) + "XXXXXX")).string();
  if (!::mkdtemp(tmpl.data()))
    throw std::runtime_error("cannot write into " + parent.string() + " for --out " + out + ": " +
                             std::strerror(errno));
  staging_ = tmpl;
  out_ = abs.string();
  lock_fd_ = ::open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  // mkdtemp makes it 0700; --out gets the mode a new folder would have.
  if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX) != 0 || ::fchmod(lock_fd_, 0777 & ~current_umask()) != 0) {
    const int err = errno;
    if (lock_fd_ >= 0) ::close(lock_fd_);
    fs::remove_all(staging_, ec);
    throw std::runtime_error("cannot prepare " + staging_ + ": " + std::strerror(err));
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
  ::close(lock_fd_);
}

std::string OutputFolder::path(std::string_view name) const { return staging_ + "/" + std::string(name); }

void OutputFolder::commit() {
  std::error_code ec;
  // A new --out (or an empty one): the staging folder takes its name.
  if (::rename(staging_.c_str(), out_.c_str()) == 0) {
    committed_ = true;
    return;
  }
  if (errno != EEXIST && errno != ENOTEMPTY)
    throw std::runtime_error("cannot write " + out_ + ": " + std::strerror(errno));
  // The previous outputs and the new ones trade places in one step; the
  // previous ones are then removed from the staging name.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    fs::remove_all(staging_, ec);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS)
    throw std::runtime_error("cannot replace " + out_ + ": " + std::strerror(errno));
  // A file system without RENAME_EXCHANGE: the previous set is moved aside
  // first, so for a moment --out is missing, but it never holds a mix.
  const std::string old = staging_ + ".old";
  if (::rename(out_.c_str(), old.c_str()) != 0)
    throw std::runtime_error("cannot replace " + out_ + ": " + std::strerror(errno));
  if (::rename(staging_.c_str(), out_.c_str()) != 0) {
    const int err = errno;
    ::rename(old.c_str(), out_.c_str());
    throw std::runtime_error("cannot replace " + out_ + ": " + std::strerror(err));
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace vh::io
