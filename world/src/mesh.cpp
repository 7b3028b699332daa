#include "mesh.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string_view>

#include <glm/common.hpp>
#include <tiny_obj_loader.h>

namespace vh::world {
namespace {

// Segments around the Y axis and rings per quarter circle for curved shapes:
// 32 segments keep a facet's deviation from the true circle under 0.5 % of
// the radius (1 - cos(pi/32)).
constexpr int kSegments = 32;
constexpr int kQuarterRings = 8;

// One point of a surface of revolution's profile: ring radius as a fraction of
// the shape's x/z half extents, at height y (metres).
struct ProfilePoint {
  float scale;
  float y;
};

// A closed surface of revolution about +Y. The first and last profile points
// are poles (scale 0); the ones between become rings of kSegments vertices.
// Rings run in angle from +X towards +Z, which makes the triangles below
// counter-clockwise seen from outside.
TriangleMesh lathe(const std::vector<ProfilePoint>& profile, float rx, float rz) {
  TriangleMesh m;
  const auto rings = static_cast<std::uint32_t>(profile.size() - 2);
  m.vertices.reserve(2 + rings * kSegments);
  m.vertices.emplace_back(0.0f, profile.front().y, 0.0f);
  for (std::size_t i = 1; i + 1 < profile.size(); ++i) {
    for (int j = 0; j < kSegments; ++j) {
      const double a = 2.0 * std::numbers::pi * j / kSegments;
      m.vertices.emplace_back(static_cast<float>(rx * profile[i].scale * std::cos(a)), profile[i].y,
                              static_cast<float>(rz * profile[i].scale * std::sin(a)));
    }
  }
  const auto top = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0.0f, profile.back().y, 0.0f);

  const auto ring = [](std::uint32_t r, int j) {
    return 1 + r * kSegments + static_cast<std::uint32_t>(j % kSegments);
  };
  for (int j = 0; j < kSegments; ++j) {
    m.indices.insert(m.indices.end(), {0, ring(0, j), ring(0, j + 1)});
  }
  for (std::uint32_t r = 0; r + 1 < rings; ++r) {
    for (int j = 0; j < kSegments; ++j) {
      const std::uint32_t a = ring(r, j), b = ring(r, j + 1), c = ring(r + 1, j + 1),
                          d = ring(r + 1, j);
      m.indices.insert(m.indices.end(), {a, d, c, a, c, b});
    }
  }
  for (int j = 0; j < kSegments; ++j) {
    m.indices.insert(m.indices.end(), {top, ring(rings - 1, j + 1), ring(rings - 1, j)});
  }
  return m;
}

// A quarter of an ellipse from the equator (t = 0) towards a pole (t = 1), as
// profile points at base height y0 with vertical radius ry and direction sign.
void add_cap(std::vector<ProfilePoint>& p, float y0, float ry, float sign, bool from_pole) {
  for (int k = 0; k <= kQuarterRings; ++k) {
    const int step = from_pole ? kQuarterRings - k : k;
    const double a = 0.5 * std::numbers::pi * step / kQuarterRings;
    p.push_back({static_cast<float>(std::cos(a)), static_cast<float>(y0 + sign * ry * std::sin(a))});
  }
}

TriangleMesh box(const glm::vec3& s) {
  const float x = s.x * 0.5f, z = s.z * 0.5f, y = s.y;
  TriangleMesh m;
  // Bit 0 of the index picks +x, bit 1 +y, bit 2 +z.
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? x : -x, (i & 2) ? y : 0.0f, (i & 4) ? z : -z);
  }
  m.indices = {0, 4, 6, 0, 6, 2,   // -x
               1, 3, 7, 1, 7, 5,   // +x
               0, 1, 5, 0, 5, 4,   // -y
               2, 6, 7, 2, 7, 3,   // +y
               0, 2, 3, 0, 3, 1,   // -z
               4, 5, 7, 4, 7, 6};  // +z
  return m;
}

TriangleMesh sphere(const glm::vec3& s) {
  std::vector<ProfilePoint> p;
  const float ry = s.y * 0.5f;
  add_cap(p, ry, ry, -1.0f, true);
  p.pop_back();  // the equator is the first point of the upper cap
  add_cap(p, ry, ry, 1.0f, false);
  p.front().scale = 0.0f;
  p.back().scale = 0.0f;
  return lathe(p, s.x * 0.5f, s.z * 0.5f);
}

TriangleMesh cylinder(const glm::vec3& s) {
  return lathe({{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, s.y}, {0.0f, s.y}}, s.x * 0.5f, s.z * 0.5f);
}

// The caps are half ellipsoids whose vertical radius is the mean horizontal
// radius, or half the height when the capsule is shorter than it is wide.
TriangleMesh capsule(const glm::vec3& s) {
  const float rx = s.x * 0.5f, rz = s.z * 0.5f;
  const float c = std::min(0.5f * (rx + rz), s.y * 0.5f);
  std::vector<ProfilePoint> p;
  add_cap(p, c, c, -1.0f, true);
  if (s.y - c > c) {
    add_cap(p, s.y - c, c, 1.0f, false);
  } else {
    p.pop_back();
    add_cap(p, c, c, 1.0f, false);
  }
  p.front().scale = 0.0f;
  p.back().scale = 0.0f;
  return lathe(p, rx, rz);
}

// tinyobjloader reads what it can and takes anything else for 0 ("v a b c",
// "v nan 0 0", an index past 2^63), so the statements the mesh depends on are
// checked first, each error at its file:line:column: 'v' has three finite
// numbers (finite extras, a w or a colour, may follow), 'vt' and 'vn' finite
// numbers, 'f' at least three vertices whose indices name data defined above
// it (1..N, or -1..-N counting back from the last one).
class ObjChecker {
 public:
  ObjChecker(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  // Returns the number of faces ('f' lines).
  std::size_t run() {
    std::size_t pos = 0;
    while (pos < text_.size()) {
      std::size_t nl = text_.find('\n', pos);
      if (nl == std::string_view::npos) nl = text_.size();
      line_start_ = pos;
      ++line_;
      statement(text_.substr(pos, nl - pos));
      pos = nl + 1;
    }
    return faces_;
  }

 private:
  // Splits into words_, reused from line to line (no allocation per line).
  const std::vector<std::string_view>& words(std::string_view s) {
    std::vector<std::string_view>& out = words_;
    out.clear();
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
      std::size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
      if (j > i) out.push_back(s.substr(i, j - i));
      i = j;
    }
    return out;
  }

  static std::string shown(std::string_view w) {
    constexpr std::size_t kShown = 40;
    return w.size() <= kShown ? std::string(w) : std::string(w.substr(0, kShown)) + "...";
  }

  [[noreturn]] void fail(std::string_view at, const std::string& message) const {
    const auto column = static_cast<int>(at.data() - text_.data() - line_start_) + 1;
    throw InputError(SourceLoc{file_, line_, column}, message);
  }

  void number(std::string_view w, const std::string& what) const {
    std::string_view n = w;
    if (!n.empty() && n.front() == '+') n.remove_prefix(1);
    double v = 0.0;
    auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
    if (n.empty() || ec != std::errc() || p != n.data() + n.size() || !std::isfinite(v))
      fail(w, "expected a finite number for " + what + ", got '" + shown(w) + "'");
  }

  // One index of a face vertex "v/vt/vn" into `count` items defined so far.
  void index(std::string_view w, std::string_view whole, std::size_t count, const char* what) const {
    long long i = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), i);
    const auto n = static_cast<long long>(count);
    if (w.empty() || ec != std::errc() || p != w.data() + w.size() || i == 0 || i > n || i < -n)
      fail(w.empty() ? whole : w, "expected " + std::string(what) + " index from 1 to " + std::to_string(n) +
                                      " (or -1 to -" + std::to_string(n) + " counting back), got '" +
                                      shown(w.empty() ? whole : w) + "'");
  }

  void statement(std::string_view line) {
    const auto& w = words(line);
    if (w.empty() || w[0].front() == '#') return;
    const std::string_view end = line.substr(line.size());
    if (w[0] == "v") {
      static const char* const axes[] = {"x", "y", "z"};
      if (w.size() < 4) fail(end, "expected 3 numbers (x y z) after 'v', got " + std::to_string(w.size() - 1));
      for (std::size_t i = 1; i < w.size(); ++i)
        number(w[i], i <= 3 ? axes[i - 1] : "the vertex's value " + std::to_string(i));
      ++vertices_;
    } else if (w[0] == "vt" || w[0] == "vn") {
      for (std::size_t i = 1; i < w.size(); ++i) number(w[i], "'" + std::string(w[0]) + "' value " + std::to_string(i));
      ++(w[0] == "vt" ? texcoords_ : normals_);
    } else if (w[0] == "f") {
      if (w.size() < 4) fail(end, "expected at least 3 vertices after 'f', got " + std::to_string(w.size() - 1));
      ++faces_;
      for (std::size_t i = 1; i < w.size(); ++i) {
        std::string_view v = w[i];
        std::size_t a = v.find('/');
        index(v.substr(0, a), v, vertices_, "a vertex");
        if (a == std::string_view::npos) continue;
        std::string_view rest = v.substr(a + 1);
        std::size_t b = rest.find('/');
        if (b != 0) index(rest.substr(0, b), v, texcoords_, "a texture coordinate");
        if (b != std::string_view::npos) index(rest.substr(b + 1), v, normals_, "a normal");
      }
    }
  }

  std::string_view text_;
  const std::string& file_;
  int line_ = 0;
  std::size_t line_start_ = 0;
  std::size_t vertices_ = 0, texcoords_ = 0, normals_ = 0, faces_ = 0;
  std::vector<std::string_view> words_;
};

constexpr const char* kNoTriangles = "OBJ mesh has no triangles (expected 'f' lines with 3 or more vertices)";

TriangleMesh obj_mesh(const Shape& shape) {
  const SourceLoc loc{shape.mesh, 0, 0};
  // Regular files only: a folder reads as empty, and a device such as
  // /dev/zero would never end.
  std::error_code ec;
  if (!std::filesystem::exists(shape.mesh, ec)) throw InputError(loc, "cannot open " + shape.mesh);
  if (!std::filesystem::is_regular_file(shape.mesh, ec))
    throw InputError(loc, shape.mesh + " is not a regular file (a folder or a device)");
  std::ifstream in(shape.mesh, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) throw InputError(loc, "cannot read " + shape.mesh);
  const std::string text = bytes.str();
  // No face: nothing for tinyobjloader to triangulate (and no need to parse a
  // large file twice to find that out).
  if (ObjChecker(text, shape.mesh).run() == 0) throw InputError(loc, kNoTriangles);

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  // From the text already read and checked; materials are not used.
  if (!reader.ParseFromString(text, std::string(), config)) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    throw InputError(loc, "cannot read OBJ mesh" + (why.empty() ? std::string() : ": " + why));
  }
  const auto& coords = reader.GetAttrib().vertices;
  const auto vertex_count = static_cast<int>(coords.size() / 3);

  TriangleMesh m;
  for (const auto& s : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const auto fv : s.mesh.num_face_vertices) {
      // Triangulation leaves only triangles; anything else (points, lines) is skipped.
      if (fv == 3) {
        for (std::size_t k = 0; k < 3; ++k) {
          const int vi = s.mesh.indices[offset + k].vertex_index;
          if (vi < 0 || vi >= vertex_count) {
            throw InputError(loc, "OBJ face refers to vertex " + std::to_string(vi + 1) +
                                      " but the file has " + std::to_string(vertex_count));
          }
          m.indices.push_back(static_cast<std::uint32_t>(vi));
        }
      }
      offset += fv;
    }
  }
  if (m.indices.empty()) throw InputError(loc, kNoTriangles);

  // Only the vertices faces use count towards the bounds, and only those are kept.
  std::vector<std::uint32_t> remap(static_cast<std::size_t>(vertex_count),
                                   std::numeric_limits<std::uint32_t>::max());
  for (auto& idx : m.indices) {
    if (remap[idx] == std::numeric_limits<std::uint32_t>::max()) {
      remap[idx] = static_cast<std::uint32_t>(m.vertices.size());
      m.vertices.emplace_back(coords[3 * idx], coords[3 * idx + 1], coords[3 * idx + 2]);
    }
    idx = remap[idx];
  }
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const auto& v : m.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  for (const auto& v : m.vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      throw InputError(loc, "OBJ mesh has a non-finite vertex coordinate");
    }
  }
  // Each axis is stretched so the bounds equal shape.size; a flat axis keeps
  // its (zero) extent. Positive scales keep the winding.
  const glm::vec3 extent = hi - lo;
  glm::vec3 scale(1.0f);
  for (int a = 0; a < 3; ++a) {
    if (extent[a] > 0.0f) scale[a] = shape.size[a] / extent[a];
  }
  const glm::vec3 base((lo.x + hi.x) * 0.5f, lo.y, (lo.z + hi.z) * 0.5f);
  for (auto& v : m.vertices) v = (v - base) * scale;
  return m;
}

}  // namespace

TriangleMesh tessellate(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::Box:
      return box(shape.size);
    case ShapeKind::Sphere:
      return sphere(shape.size);
    case ShapeKind::Cylinder:
      return cylinder(shape.size);
    case ShapeKind::Capsule:
      return capsule(shape.size);
    case ShapeKind::Mesh:
      return obj_mesh(shape);
  }
  return box(shape.size);
}

}  // namespace vh::world
