// Bad input, end to end: every row of cases.jsonl runs the built `vhuman` binary
// once, in a fresh folder, and checks how it answers (docs/reliability.md,
// "Bad input, end to end"):
//   * the exit code the row expects (2 for a usage or input error, 0 where the
//     REPL answers and goes on), and no death by a signal;
//   * its message matches the row's `where` (the location: file:line:column,
//     the flag, or the quoted words of an instruction) and `what` (what was
//     expected) regular expressions, on the row's stream;
//   * no sanitizer report, and output of bounded size (a message is not a copy
//     of a 50 MB input);
//   * the folder it ran in is byte for byte as it was: no partial output file,
//     no leftover temporary, previous outputs intact (a row may name files the
//     command is meant to create, such as a REPL's :trace);
//   * it ends: a run still going after kKillAfter is killed and the row fails.
#include <fcntl.h>
#include <regex.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Turns a hang into a failure; not a performance assertion (rows take well
// under a second each).
constexpr auto kKillAfter = std::chrono::seconds(60);
// Default bound on each of stdout and stderr, bytes: a message names where and
// what, it does not echo a huge input back.
constexpr std::size_t kDefaultMaxOutput = 64 * 1024;

// The entry points and kinds of bad input a row may name; a typo in the table
// fails the load instead of inventing a category.
const std::set<std::string> kEntries = {"flags", "repl", "parse", "story", "test", "scene", "obj", "data"};
const std::set<std::string> kKinds = {"empty",      "truncated", "wrong-type", "huge",        "huge-line",
                                      "binary",     "non-utf8",  "nan-inf",    "deep",        "unknown-name",
                                      "removed-ref", "out-of-range", "missing", "duplicate",  "bad-path"};

struct Case {
  std::string id, entry, kind;
  json files;   // name → content spec
  json stdin_;  // content spec, or null
  std::vector<std::string> args;
  int exit = 0;
  std::string stream = "stderr";
  std::string where, what, also;  // POSIX extended regular expressions
  std::size_t max_output = kDefaultMaxOutput;
  std::set<std::string> writes;  // paths (relative) the command may create
  int line = 0;  // in cases.jsonl
};

// gtest names a failing parameter by this, not by a dump of its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.id; }

// Content specs (see the header of cases.jsonl): a string is its UTF-8 bytes;
// {"bytes": S}: each character of S (U+0000..U+00FF) is one byte, for input
// that is not UTF-8; {"repeat": SPEC, "times": N}; {"concat": [SPEC, ...]};
// {"random": N, "seed": S}: N bytes from a fixed xorshift generator;
// {"numbered": S, "times": N}: S N times with '#' replaced by 0 … N-1.
std::string content(const json& spec) {
  if (spec.is_string()) return spec.get<std::string>();
  if (!spec.is_object()) throw std::runtime_error("content must be a string or an object: " + spec.dump());
  if (spec.contains("bytes")) {
    std::string out;
    const std::string utf8 = spec.at("bytes").get<std::string>();
    for (std::size_t i = 0; i < utf8.size(); ++i) {
      auto c = static_cast<unsigned char>(utf8[i]);
      if (c < 0x80) {
        out += static_cast<char>(c);
      } else if ((c == 0xC2 || c == 0xC3) && i + 1 < utf8.size()) {
        out += static_cast<char>(((c & 0x03) << 6) | (static_cast<unsigned char>(utf8[++i]) & 0x3F));
      } else {
        throw std::runtime_error("\"bytes\" takes characters U+0000..U+00FF only");
      }
    }
    return out;
  }
  if (spec.contains("numbered")) {
    // {"numbered": S, "times": N}: S N times, each '#' in it replaced by the
    // copy's number (0 to N-1), for inputs of many distinct names.
    const std::string unit = content(spec.at("numbered"));
    std::string out;
    for (std::size_t i = 0, n = spec.at("times").get<std::size_t>(); i < n; ++i)
      for (char ch : unit) out += ch == '#' ? std::to_string(i) : std::string(1, ch);
    return out;
  }
  if (spec.contains("repeat")) {
    const std::string unit = content(spec.at("repeat"));
    const std::size_t total = unit.size() * spec.at("times").get<std::size_t>();
    if (total == 0) return {};
    // By doubling: 50 MB in a few copies, not millions of appends.
    std::string out = unit;
    out.reserve(total);
    while (out.size() * 2 <= total) out += out;
    out.append(out, 0, total - out.size());
    return out;
  }
  if (spec.contains("concat")) {
    std::string out;
    for (const json& part : spec.at("concat")) out += content(part);
    return out;
  }
  if (spec.contains("random")) {
    const auto n = spec.at("random").get<std::size_t>();
    std::uint64_t x = spec.value("seed", std::uint64_t{88172645463325252ull}) | 1;
    std::string out(n, '\0');
    for (char& c : out) {
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      c = static_cast<char>(x >> 56);
    }
    return out;
  }
  throw std::runtime_error("unknown content spec: " + spec.dump());
}

std::vector<Case> load_cases() {
  std::ifstream in(VH_BADINPUT_CASES);
  if (!in) throw std::runtime_error("cannot read " VH_BADINPUT_CASES);
  std::vector<Case> out;
  std::set<std::string> ids;
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    if (text.find_first_not_of(" \t") == std::string::npos || text[text.find_first_not_of(" \t")] == '#')
      continue;
    const std::string at = std::string(VH_BADINPUT_CASES) + ":" + std::to_string(number) + ": ";
    json row;
    try {
      row = json::parse(text);
    } catch (const json::exception& e) {
      throw std::runtime_error(at + e.what());
    }
    Case c;
    c.line = number;
    c.id = row.at("id").get<std::string>();
    c.entry = row.at("entry").get<std::string>();
    c.kind = row.at("kind").get<std::string>();
    c.files = row.value("files", json::object());
    c.stdin_ = row.value("stdin", json());
    // Arguments are content specs too, so one can hold bytes that are not UTF-8.
    for (const json& a : row.at("args")) c.args.push_back(content(a));
    c.exit = row.at("exit").get<int>();
    c.stream = row.value("stream", std::string("stderr"));
    c.where = row.at("where").get<std::string>();
    c.what = row.at("what").get<std::string>();
    c.also = row.value("also", std::string());
    c.max_output = row.value("max_output", kDefaultMaxOutput);
    for (const json& w : row.value("writes", json::array())) c.writes.insert(w.get<std::string>());
    for (const auto& [key, value] : row.items()) {
      static const std::set<std::string> known = {"id",     "entry", "kind", "files", "stdin", "args",
                                                  "exit",   "stream", "where", "what", "also", "max_output", "writes"};
      if (!known.count(key)) throw std::runtime_error(at + "unknown field \"" + key + "\"");
    }
    if (c.id.empty() || c.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      throw std::runtime_error(at + "id must be lower-case letters, digits and '_'");
    if (!ids.insert(c.id).second) throw std::runtime_error(at + "duplicate id " + c.id);
    if (!kEntries.count(c.entry)) throw std::runtime_error(at + "unknown entry " + c.entry);
    if (!kKinds.count(c.kind)) throw std::runtime_error(at + "unknown kind " + c.kind);
    if (c.stream != "stderr" && c.stream != "stdout") throw std::runtime_error(at + "stream is stderr or stdout");
    if (c.where.empty() || c.what.empty())
      throw std::runtime_error(at + "every row says where the message points and what it expects");
    out.push_back(std::move(c));
  }
  return out;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = load_cases();
  return all;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_all(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

// What a folder holds: each entry's relative path → its type, size and bytes'
// FNV-1a hash (for a file over 1 MiB, a generated input, its modification time
// instead of reading it twice), so any new, removed or changed file shows.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  constexpr std::uintmax_t kHashed = 1024 * 1024;
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::string rel = fs::relative(e.path(), dir).string();
    // Links and pipes are not followed or read (a pipe would block).
    const fs::file_status st = e.symlink_status();
    if (fs::is_symlink(st)) {
      out[rel] = "link to " + fs::read_symlink(e.path()).string();
      continue;
    }
    if (fs::is_fifo(st)) {
      out[rel] = "pipe";
      continue;
    }
    if (e.is_directory()) {
      out[rel] = "folder";
      continue;
    }
    std::string what = "file of " + std::to_string(e.file_size()) + " bytes, ";
    if (e.file_size() > kHashed) {
      what += "modified at " + std::to_string(e.last_write_time().time_since_epoch().count());
    } else {
      std::uint64_t h = 14695981039346656037ull;
      for (unsigned char c : read_all(e.path())) h = (h ^ c) * 1099511628211ull;
      what += "hash " + std::to_string(h);
    }
    out[rel] = what;
  }
  return out;
}

struct Outcome {
  bool hung = false;
  int status = 0;
  std::string out, err;
};

Outcome run_vhuman(const Case& c, const fs::path& work, const fs::path& io) {
  const fs::path in_path = io / "stdin", out_path = io / "stdout", err_path = io / "stderr";
  write_all(in_path, c.stdin_.is_null() ? std::string() : content(c.stdin_));
  std::vector<std::string> argv_s = {VH_VHUMAN};
  argv_s.insert(argv_s.end(), c.args.begin(), c.args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string home = io.string();

  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    setpgid(0, 0);
    int in = open(in_path.c_str(), O_RDONLY);
    int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 ||
        chdir(work.c_str()) != 0 || setenv("HOME", home.c_str(), 1) != 0)
      _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Outcome r;
  const auto deadline = std::chrono::steady_clock::now() + kKillAfter;
  while (true) {
    pid_t done = waitpid(pid, &r.status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
      waitpid(pid, &r.status, 0);
      r.hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.out = read_all(out_path);
  r.err = read_all(err_path);
  return r;
}

bool matches(const std::string& pattern, const std::string& text) {
  regex_t re;
  if (regcomp(&re, pattern.c_str(), REG_EXTENDED | REG_NOSUB) != 0)
    throw std::runtime_error("bad regular expression: " + pattern);
  bool ok = regexec(&re, text.c_str(), 0, nullptr, 0) == 0;
  regfree(&re);
  return ok;
}

// For failure messages: the start of a stream, never megabytes of it.
std::string head(const std::string& s) {
  constexpr std::size_t kShown = 2000;
  return s.size() <= kShown ? s : s.substr(0, kShown) + "\n[... " + std::to_string(s.size() - kShown) + " more bytes]";
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, AnswersClearly) {
  const Case& c = GetParam();
  SCOPED_TRACE("cases.jsonl:" + std::to_string(c.line) + " (" + c.entry + ", " + c.kind + ")");
  const fs::path root = fs::temp_directory_path() / ("vh-badinput-" + c.id + "-" + std::to_string(getpid()));
  fs::remove_all(root);
  const fs::path work = root / "work", io = root / "io";
  fs::create_directories(work);
  fs::create_directories(io);
  for (const auto& [name, spec] : c.files.items()) {
    if (spec.is_object() && spec.contains("folder")) {
      fs::create_directories(work / name);
    } else if (spec.is_object() && spec.contains("link")) {
      fs::create_directories((work / name).parent_path());
      fs::create_symlink(spec.at("link").get<std::string>(), work / name);
    } else if (spec.is_object() && spec.contains("fifo")) {
      fs::create_directories((work / name).parent_path());
      if (mkfifo((work / name).c_str(), 0644) != 0) throw std::runtime_error("cannot make a pipe " + name);
    } else {
      write_all(work / name, content(spec));
    }
  }
  const auto before = snapshot(work);

  const Outcome r = run_vhuman(c, work, io);
  ASSERT_FALSE(r.hung) << "still running after " << kKillAfter.count() << " s; killed";
  ASSERT_FALSE(WIFSIGNALED(r.status)) << "killed by signal " << WTERMSIG(r.status) << "\nstderr:\n" << head(r.err);
  ASSERT_TRUE(WIFEXITED(r.status));
  const std::string& message = c.stream == "stdout" ? r.out : r.err;
  EXPECT_EQ(WEXITSTATUS(r.status), c.exit) << "stdout:\n" << head(r.out) << "\nstderr:\n" << head(r.err);
  EXPECT_TRUE(matches(c.where, message)) << "the message does not say where /" << c.where << "/:\n" << head(message);
  EXPECT_TRUE(matches(c.what, message)) << "the message does not say what was expected /" << c.what << "/:\n"
                                        << head(message);
  if (!c.also.empty()) {
    EXPECT_TRUE(matches(c.also, r.out)) << "stdout does not match /" << c.also << "/:\n" << head(r.out);
  }
  for (const char* report : {"Sanitizer", "runtime error:", "terminate called", "Assertion"})
    EXPECT_EQ(r.err.find(report), std::string::npos) << "stderr has '" << report << "':\n" << head(r.err);
  EXPECT_LE(r.out.size(), c.max_output) << "stdout is " << r.out.size() << " bytes";
  EXPECT_LE(r.err.size(), c.max_output) << "stderr is " << r.err.size() << " bytes";

  const auto after = snapshot(work);
  for (const auto& [path, what] : after) {
    auto it = before.find(path);
    if (it == before.end()) {
      if (!c.writes.count(path)) ADD_FAILURE() << "left behind: " << path << " (" << what << ")";
    } else {
      EXPECT_EQ(what, it->second) << "changed: " << path;
    }
  }
  for (const auto& [path, what] : before) EXPECT_TRUE(after.count(path)) << "removed: " << path;

  if (!HasFailure()) fs::remove_all(root);
  else std::cerr << "left for inspection: " << root << "\n";
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.id; });

}  // namespace
