#include "vh/io/bvh.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "vh/base/angles.h"
#include "vh/io/file_output.h"
#include "vh/base/diagnostic.h"

namespace vh::io {

namespace {

using motion::Joint;
using motion::kJointCount;

constexpr double kRadToDeg = 180.0 / kPiDouble;
constexpr float kEyeEnd = 0.03f;       // metres ahead of the eye for its End Site
constexpr float kChinToHeight = 0.870f;  // chin (Head joint) height / stature, Drillis & Contini

std::array<std::vector<std::size_t>, kJointCount> children_of(const motion::Skeleton& s) {
  std::array<std::vector<std::size_t>, kJointCount> c;
  for (std::size_t i = 1; i < kJointCount; ++i) c[static_cast<std::size_t>(s.parent[i])].push_back(i);
  return c;
}

// The head's top: a joint of the file only, the Head's last child, that
// carries the End Site at the crown so that the file's figure is as tall as
// the agent (its rotation channels are always 0). In the column order it is
// kJointCount.
constexpr std::string_view kHeadTop = "HeadTop";
constexpr std::size_t kHeadTopColumn = kJointCount;

// Depth-first order, children in joint order: the order of the MOTION columns.
void depth_first(const std::array<std::vector<std::size_t>, kJointCount>& children, std::size_t j,
                 std::vector<std::size_t>& out) {
  out.push_back(j);
  for (std::size_t c : children[j]) depth_first(children, c, out);
  if (j == motion::index(Joint::Head)) out.push_back(kHeadTopColumn);
}

// Euler angles (radians) with R = Rz(z) · Rx(x) · Ry(y).
glm::dvec3 zxy_angles(const glm::quat& qf) {
  const glm::dquat q = glm::normalize(glm::dquat(qf.w, qf.x, qf.y, qf.z));
  const glm::dmat3 m = glm::mat3_cast(q);  // m[col][row]
  // M21 = sin x; (M20, M22) = cos x (-sin y, cos y); (M01, M11) = cos x (-sin z, cos z).
  const double sx = std::clamp(m[1][2], -1.0, 1.0);
  const double x = std::asin(sx);
  if (std::abs(sx) > 0.9999999) return {x, 0.0, std::atan2(m[0][1], m[0][0])};
  return {x, std::atan2(-m[0][2], m[2][2]), std::atan2(-m[1][0], m[1][1])};
}

void put(std::string& s, const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a);
  s += buf;
}

void put_vec(std::string& s, const glm::vec3& v) {
  put(s, "%.6f", v.x);
  put(s, " %.6f", v.y);
  put(s, " %.6f", v.z);
}

std::optional<glm::vec3> end_site(const motion::Skeleton& s, Joint j) {
  switch (j) {
    case Joint::LeftEye:
    case Joint::RightEye:
    case Joint::LeftEyelid:
    case Joint::RightEyelid: return glm::vec3(0.0f, 0.0f, kEyeEnd);
    case Joint::Jaw: return glm::vec3(0.0f, -0.045f, 0.06f) * s.height;  // to the chin
    case Joint::LeftHand: return glm::vec3(s.hand_length, 0.0f, 0.0f);
    case Joint::RightHand: return glm::vec3(-s.hand_length, 0.0f, 0.0f);
    case Joint::LeftToeBase:
    case Joint::RightToeBase: return glm::vec3(0.0f, 0.0f, s.toe_length);
    default: return std::nullopt;
  }
}

void write_joint(std::string& out, const motion::Skeleton& s,
                 const std::array<std::vector<std::size_t>, kJointCount>& children, std::size_t j, int depth) {
  // Appended piecewise: chained std::string + trips GCC 12's -Wrestrict.
  const std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
  out.append(pad).append(j == 0 ? "ROOT " : "JOINT ").append(motion::joint_name(static_cast<Joint>(j)));
  out.append("\n").append(pad).append("{\n").append(pad).append("  OFFSET ");
  put_vec(out, s.offset[j]);
  out.append("\n").append(pad);
  out.append(j == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                    : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
  for (std::size_t c : children[j]) write_joint(out, s, children, c, depth + 1);
  if (j == motion::index(Joint::Head)) {
    // Halfway up the head, its End Site at the crown.
    const std::string in(static_cast<std::size_t>(depth + 1) * 2, ' ');
    const glm::vec3 half(0.0f, 0.5f * s.head_length, 0.0f);
    out.append(in).append("JOINT ").append(kHeadTop).append("\n").append(in).append("{\n").append(in).append("  OFFSET ");
    put_vec(out, half);
    out.append("\n").append(in).append("  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    out.append(in).append("  End Site\n").append(in).append("  {\n").append(in).append("    OFFSET ");
    put_vec(out, half);
    out.append("\n").append(in).append("  }\n").append(in).append("}\n");
  }
  if (children[j].empty()) {
    const glm::vec3 e = end_site(s, static_cast<Joint>(j)).value_or(glm::vec3(0.0f));
    out.append(pad).append("  End Site\n").append(pad).append("  {\n").append(pad).append("    OFFSET ");
    put_vec(out, e);
    out.append("\n").append(pad).append("  }\n");
  }
  out.append(pad).append("}\n");
}

// ---------------------------------------------------------------------------
// Reading.

struct Token {
  std::string_view text;
  std::size_t offset = 0;
};

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  std::optional<Token> next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return Token{text_.substr(start, pos_ - start), start};
  }

  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    throw InputError(locate(file_, text_, offset), message);
  }
  [[noreturn]] void fail_at_end(const std::string& message) const { fail(text_.size(), message); }

  Token expect_any(const std::string& what) {
    const auto t = next();
    if (!t) fail_at_end("expected " + what + ", found the end of the file");
    return *t;
  }

  Token expect(std::string_view word) {
    std::string quoted(1, '"');
    quoted.append(word).append(1, '"');
    const Token t = expect_any(quoted);
    if (t.text != word) fail(t.offset, "expected " + quoted + ", found \"" + std::string(t.text) + "\"");
    return t;
  }

  double number(const std::string& what) {
    const Token t = expect_any(what);
    double v = 0.0;
    const auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || p != t.text.data() + t.text.size() || !std::isfinite(v)) {
      fail(t.offset, "expected " + what + " (a number), found \"" + std::string(t.text) + "\"");
    }
    return v;
  }

  long integer(const std::string& what, long lo, long hi) {
    const Token t = expect_any(what);
    long v = 0;
    const auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || p != t.text.data() + t.text.size() || v < lo || v > hi) {
      fail(t.offset, "expected " + what + " (an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                         "), found \"" + std::string(t.text) + "\"");
    }
    return v;
  }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

enum class Channel : std::uint8_t { Xpos, Ypos, Zpos, Xrot, Yrot, Zrot };

struct FileJoint {
  std::size_t joint = 0;
  std::vector<Channel> channels;
};

struct Reader {
  explicit Reader(Lexer& l) : lex(l) {}
  Lexer& lex;
  motion::Skeleton skeleton = motion::Skeleton::humanoid(1.75f);
  std::array<bool, kJointCount> seen{};
  std::vector<FileJoint> order;
  std::optional<glm::vec3> hand_end, toe_end;
  std::optional<float> head_top;  // the crown's height above the Head joint, metres

  // The head-top joint of vhuman's files: its offset and End Site give the
  // crown; its channels are read and dropped.
  void head_top_joint() {
    lex.expect("{");
    float up = offset().y;
    lex.expect("CHANNELS");
    FileJoint fj;
    fj.joint = kHeadTopColumn;
    const long n = lex.integer("a channel count", 0, 3);
    for (long c = 0; c < n; ++c) {
      const Token t = lex.expect_any("a rotation channel name");
      if (t.text != "Xrotation" && t.text != "Yrotation" && t.text != "Zrotation")
        lex.fail(t.offset, "expected a rotation channel of HeadTop, found \"" + std::string(t.text) + "\"");
      fj.channels.push_back(Channel::Xrot);
    }
    order.push_back(std::move(fj));
    lex.expect("End");
    lex.expect("Site");
    lex.expect("{");
    up += offset().y;
    lex.expect("}");
    lex.expect("}");
    head_top = up;
  }

  glm::vec3 offset() {
    lex.expect("OFFSET");
    glm::vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = static_cast<float>(lex.number("an OFFSET coordinate"));
    return v;
  }

  void joint(int parent, const Token& name_tok) {
    const std::string name(name_tok.text);
    std::size_t j = kJointCount;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (name == motion::joint_name(static_cast<Joint>(i))) j = i;
    }
    if (j == kJointCount) {
      lex.fail(name_tok.offset, "unknown joint \"" + name + "\" (expected a vhuman joint such as LeftForeArm)");
    }
    if (seen[j]) lex.fail(name_tok.offset, "joint \"" + name + "\" is defined twice");
    const int expected_parent = motion::Skeleton::humanoid(1.75f).parent[j];
    if (expected_parent != parent) {
      const std::string want = expected_parent < 0 ? std::string("the root")
                                                   : std::string("a child of ") +
                                                         motion::joint_name(static_cast<Joint>(expected_parent));
      lex.fail(name_tok.offset, "joint \"" + name + "\" must be " + want);
    }
    seen[j] = true;
    lex.expect("{");
    skeleton.offset[j] = offset();
    lex.expect("CHANNELS");
    FileJoint fj;
    fj.joint = j;
    const long n = lex.integer("a channel count", 0, 6);
    for (long c = 0; c < n; ++c) {
      const Token t = lex.expect_any("a channel name");
      static const std::pair<std::string_view, Channel> names[] = {
          {"Xposition", Channel::Xpos}, {"Yposition", Channel::Ypos}, {"Zposition", Channel::Zpos},
          {"Xrotation", Channel::Xrot}, {"Yrotation", Channel::Yrot}, {"Zrotation", Channel::Zrot}};
      std::optional<Channel> ch;
      for (const auto& [s, v] : names) {
        if (t.text == s) ch = v;
      }
      if (!ch) lex.fail(t.offset, "expected a channel name (Xposition … Zrotation), found \"" + std::string(t.text) + "\"");
      if (*ch <= Channel::Zpos && j != 0) lex.fail(t.offset, "position channels are only supported on the root");
      fj.channels.push_back(*ch);
    }
    order.push_back(std::move(fj));
    for (;;) {
      const Token t = lex.expect_any("JOINT, End Site or \"}\"");
      if (t.text == "}") return;
      if (t.text == "JOINT") {
        const Token name = lex.expect_any("a joint name");
        if (name.text == kHeadTop && j == motion::index(Joint::Head)) head_top_joint();
        else joint(static_cast<int>(j), name);
      } else if (t.text == "End") {
        lex.expect("Site");
        lex.expect("{");
        const glm::vec3 e = offset();
        lex.expect("}");
        if (j == motion::index(Joint::LeftHand)) hand_end = e;
        if (j == motion::index(Joint::LeftToeBase)) toe_end = e;
      } else {
        lex.fail(t.offset, "expected JOINT, End Site or \"}\", found \"" + std::string(t.text) + "\"");
      }
    }
  }
};

}  // namespace

namespace {

// HIERARCHY and the MOTION header; order gets the joints' column order.
std::string bvh_head(const motion::Skeleton& skeleton, std::size_t frames, float fps, std::vector<std::size_t>& order) {
  if (!(fps > 0.0f) || !std::isfinite(fps)) throw std::invalid_argument("bvh: fps must be > 0");
  const auto children = children_of(skeleton);
  depth_first(children, 0, order);
  std::string out = "HIERARCHY\n";
  write_joint(out, skeleton, children, 0, 0);
  out += "MOTION\nFrames: " + std::to_string(frames) + "\n";
  put(out, "Frame Time: %.9g\n", 1.0 / fps);
  return out;
}

void append_frame(std::string& out, const motion::Pose& p, const std::vector<std::size_t>& order) {
  put_vec(out, p.root);
  for (std::size_t j : order) {
    if (j == kHeadTopColumn) {
      out += " 0.000000 0.000000 0.000000";
      continue;
    }
    const glm::dvec3 a = zxy_angles(p.rotation[j]) * kRadToDeg;
    put(out, " %.6f", a.z);
    put(out, " %.6f", a.x);
    put(out, " %.6f", a.y);
  }
  out += "\n";
}

}  // namespace

std::string bvh_text(const motion::Skeleton& skeleton, std::span<const motion::Pose> frames, float fps) {
  std::vector<std::size_t> order;
  std::string out = bvh_head(skeleton, frames.size(), fps, order);
  for (const motion::Pose& p : frames) append_frame(out, p, order);
  return out;
}

void write_bvh(const std::string& path, const motion::Skeleton& skeleton, std::span<const motion::Pose> frames,
               float fps) {
  write_bvh(path, skeleton, frames.size(), [&](std::size_t first, std::span<motion::Pose> out) {
    std::copy_n(frames.begin() + static_cast<std::ptrdiff_t>(first), out.size(), out.begin());
  }, fps);
}

void write_bvh(const std::string& path, const motion::Skeleton& skeleton, std::size_t frames,
               const PoseReader& poses, float fps) {
  // Poses read and lines formatted a block at a time: memory stays flat in the
  // run's length (a block is about 0.4 MB of poses and 0.7 MB of text).
  constexpr std::size_t kBlock = 1024;
  std::vector<std::size_t> order;
  AtomicFile file(path);
  file.write(bvh_head(skeleton, frames, fps, order));
  std::vector<motion::Pose> block;
  std::string text;
  for (std::size_t first = 0; first < frames; first += kBlock) {
    block.resize(std::min(kBlock, frames - first));
    poses(first, block);
    text.clear();
    for (const motion::Pose& p : block) append_frame(text, p, order);
    file.write(text);
  }
  file.commit();
}

BvhMotion parse_bvh(std::string_view text, const std::string& file) {
  Lexer lex(text, file);
  Reader r(lex);
  lex.expect("HIERARCHY");
  lex.expect("ROOT");
  r.joint(-1, lex.expect_any("the root joint's name"));
  const Token motion_tok = lex.expect("MOTION");
  // Files from before the face joints (Jaw, the eyelids) lack them: they
  // stay at their rest places, filled in below.
  auto is_face = [](std::size_t j) {
    return j == motion::index(Joint::Jaw) || j == motion::index(Joint::LeftEyelid) ||
           j == motion::index(Joint::RightEyelid);
  };
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (!r.seen[j] && !is_face(j)) {
      lex.fail(motion_tok.offset, std::string("the hierarchy lacks joint \"") +
                                      motion::joint_name(static_cast<Joint>(j)) + "\"");
    }
  }
  lex.expect("Frames:");
  const long frames = lex.integer("the frame count", 0, 10'000'000);
  lex.expect("Frame");
  lex.expect("Time:");
  const Token ft = lex.expect_any("the frame time in seconds");
  double dt = 0.0;
  const auto [p, ec] = std::from_chars(ft.text.data(), ft.text.data() + ft.text.size(), dt);
  if (ec != std::errc() || p != ft.text.data() + ft.text.size() || !(dt > 0.0) || !std::isfinite(dt)) {
    lex.fail(ft.offset, "expected the frame time in seconds (> 0), found \"" + std::string(ft.text) + "\"");
  }

  BvhMotion out;
  out.fps = static_cast<float>(1.0 / dt);
  // Stature: the crown's height (HeadTop's End Site), or from the head's rest
  // height (the Head joint sits at chin level) in files without it.
  float head_y = 0.0f;
  for (int j = static_cast<int>(motion::index(Joint::Head)); j >= 0; j = r.skeleton.parent[static_cast<std::size_t>(j)]) {
    head_y += r.skeleton.offset[static_cast<std::size_t>(j)].y;
  }
  const float height = r.head_top ? head_y + *r.head_top : head_y / kChinToHeight;
  if (!(height > 0.5f && height < 2.5f)) {
    lex.fail(motion_tok.offset, "the rest pose puts the head at " + std::to_string(head_y) +
                                    " m, which is not a human of 0.5–2.5 m (offsets must be in metres)");
  }
  const motion::Skeleton ref = motion::Skeleton::humanoid(height);
  out.skeleton = r.skeleton;
  out.skeleton.height = height;
  out.skeleton.limits = ref.limits;
  for (std::size_t j = 0; j < kJointCount; ++j)
    if (!r.seen[j]) out.skeleton.offset[j] = ref.offset[j];
  out.skeleton.head_length = height - head_y;
  out.skeleton.hand_length = r.hand_end ? glm::length(*r.hand_end) : ref.hand_length;
  out.skeleton.toe_length = r.toe_end ? glm::length(*r.toe_end) : ref.toe_length;

  out.frames.reserve(static_cast<std::size_t>(frames));
  for (long f = 0; f < frames; ++f) {
    motion::Pose pose;
    pose.root = out.skeleton.offset[0];
    const std::string what = "a channel value of frame " + std::to_string(f + 1);
    for (const FileJoint& fj : r.order) {
      glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
      for (Channel c : fj.channels) {
        const double v = lex.number(what);
        if (fj.joint == kHeadTopColumn) continue;
        const float rad = static_cast<float>(v / kRadToDeg);
        switch (c) {
          case Channel::Xpos: pose.root.x = static_cast<float>(v); break;
          case Channel::Ypos: pose.root.y = static_cast<float>(v); break;
          case Channel::Zpos: pose.root.z = static_cast<float>(v); break;
          case Channel::Xrot: q = q * glm::angleAxis(rad, glm::vec3(1, 0, 0)); break;
          case Channel::Yrot: q = q * glm::angleAxis(rad, glm::vec3(0, 1, 0)); break;
          case Channel::Zrot: q = q * glm::angleAxis(rad, glm::vec3(0, 0, 1)); break;
        }
      }
      if (fj.joint != kHeadTopColumn) pose.rotation[fj.joint] = glm::normalize(q);
    }
    out.frames.push_back(pose);
  }
  if (const auto extra = lex.next()) {
    lex.fail(extra->offset, "expected the end of the file after " + std::to_string(frames) +
                                " frames, found \"" + std::string(extra->text) + "\"");
  }
  return out;
}

BvhMotion read_bvh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot open the BVH file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  return parse_bvh(text, path);
}

}  // namespace vh::io
