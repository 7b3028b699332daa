#include "vh/motion/body_mesh.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "vh/base/angles.h"

namespace vh::motion {
namespace {

// Facets around a limb, a head or an eye, and the most a limb's rings are
// apart along it (fraction of height: 2.1 cm at 1.75 m).
constexpr int kSides = 20;
constexpr float kRingStep = 0.012f;

// A vertex's joints and weights before they are normalised and packed.
struct Influence {
  std::array<std::pair<Joint, float>, 4> w{};
  int n = 0;
  void add(Joint j, float weight) {
    if (weight <= 0.0f) return;
    for (int i = 0; i < n; ++i)
      if (w[static_cast<std::size_t>(i)].first == j) {
        w[static_cast<std::size_t>(i)].second += weight;
        return;
      }
    if (n < 4) w[static_cast<std::size_t>(n++)] = {j, weight};
  }
};

Influence only(Joint j) {
  Influence f;
  f.add(j, 1.0f);
  return f;
}

float smoothstep01(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Weights along a chain of joints at positions p (rising) of a coordinate s
// along it: joint k's share rises from 0 to 1 over [p_k - b_k, p_k + b_k],
// where it takes over from joint k - 1 (b_k: the blend's half-width, smaller
// than half of either neighbouring segment). Below p_1 - b_1 the first joint
// has it all, beyond the last blend the last joint.
struct Chain {
  std::vector<Joint> joint;
  std::vector<float> p, b;
  Influence at(float s) const {
    Influence f;
    for (std::size_t k = 1; k < joint.size(); ++k) {
      if (s >= p[k] + b[k]) continue;
      const float w = s <= p[k] - b[k] ? 0.0f : smoothstep01((s - (p[k] - b[k])) / (2.0f * b[k]));
      f.add(joint[k - 1], 1.0f - w);
      f.add(joint[k], w);
      return f;
    }
    f.add(joint.back(), 1.0f);
    return f;
  }
};

// A ring of a swept part: an ellipse about `centre` in the plane across the
// part's axis, half-axes ra along the part's side vector and rb along
// axis × side (metres); ra = rb = 0 makes a pole (one vertex).
struct Ring {
  glm::vec3 centre;
  float ra, rb;
  Influence influence;
};

// The rings with more between them where two neighbours (not poles) are
// further apart than `step` along the chain coordinate s (one per ring), so
// that every blend of weights across a joint is spanned by a few rings and
// the surface bends smoothly there.
std::vector<Ring> densified(const std::vector<Ring>& in, const std::vector<float>& s, const Chain& chain, float step) {
  std::vector<Ring> out;
  auto pole = [](const Ring& r) { return r.ra <= 0.0f && r.rb <= 0.0f; };
  for (std::size_t k = 0; k < in.size(); ++k) {
    out.push_back(in[k]);
    if (k + 1 == in.size() || pole(in[k]) || pole(in[k + 1])) continue;
    const int n = static_cast<int>(std::ceil(std::abs(s[k + 1] - s[k]) / step));
    for (int i = 1; i < n; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(n);
      out.push_back({in[k].centre + t * (in[k + 1].centre - in[k].centre), in[k].ra + t * (in[k + 1].ra - in[k].ra),
                     in[k].rb + t * (in[k + 1].rb - in[k].rb), chain.at(s[k] + t * (s[k + 1] - s[k]))});
    }
  }
  return out;
}

class Builder {
 public:
  explicit Builder(BodyMesh& m) : m_(m) {}

  // A part swept through rings along `axis` (unit; the direction the rings
  // advance in), `side` a unit vector across it.
  void sweep(BodyRegion region, const std::vector<Ring>& rings, glm::vec3 axis, glm::vec3 side) {
    const glm::vec3 across = glm::cross(axis, side);
    std::vector<std::uint32_t> first;  // each ring's first vertex
    for (const Ring& r : rings) {
      first.push_back(static_cast<std::uint32_t>(m_.position.size()));
      const bool pole = r.ra <= 0.0f && r.rb <= 0.0f;
      for (int i = 0; i < (pole ? 1 : kSides); ++i) {
        const float th = 2.0f * kPi * static_cast<float>(i) / kSides;
        vertex(r.centre + std::cos(th) * r.ra * side + std::sin(th) * r.rb * across, r.influence);
      }
    }
    auto& tri = m_.triangles[static_cast<std::size_t>(region)];
    auto ring_size = [&](std::size_t k) { return rings[k].ra <= 0.0f && rings[k].rb <= 0.0f ? 1u : kSides; };
    for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
      const std::uint32_t a0 = first[k], b0 = first[k + 1];
      for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kSides); ++i) {
        const std::uint32_t j = (i + 1) % kSides;
        const bool pa = ring_size(k) == 1, pb = ring_size(k + 1) == 1;
        if (pa && pb) break;
        if (pa) tri.insert(tri.end(), {a0, b0 + j, b0 + i});
        else if (pb) tri.insert(tri.end(), {a0 + i, a0 + j, b0});
        else tri.insert(tri.end(), {a0 + i, a0 + j, b0 + i, a0 + j, b0 + j, b0 + i});
      }
    }
  }

  // A spheroid (or a zone of it) about `centre`, swept from polar angle a0
  // to a1 (radians from the pole at centre + r_axis · axis) along -axis:
  // radii r_axis along the axis, ra along side, rb across. influence(p)
  // gives each ring's weights from its centre.
  template <typename F>
  void zone(BodyRegion region, glm::vec3 centre, glm::vec3 axis, glm::vec3 side, float r_axis, float ra, float rb,
            float a0, float a1, int steps, F influence) {
    std::vector<Ring> rings;
    for (int k = 0; k <= steps; ++k) {
      const float a = a0 + (a1 - a0) * static_cast<float>(k) / static_cast<float>(steps);
      const float s = (a <= 0.0f || a >= kPi) ? 0.0f : std::sin(a);
      const glm::vec3 c = centre + axis * (r_axis * std::cos(a));
      rings.push_back({c, ra * s, rb * s, influence(c)});
    }
    sweep(region, rings, -axis, side);
  }

  // Outward normals: each vertex's faces' normals, area-weighted.
  void finish_normals() {
    m_.normal.assign(m_.position.size(), glm::vec3(0.0f));
    for (const auto& tri : m_.triangles)
      for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
        const glm::vec3 &a = m_.position[tri[t]], &b = m_.position[tri[t + 1]], &c = m_.position[tri[t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        for (std::size_t k = 0; k < 3; ++k) m_.normal[tri[t + k]] += n;
      }
    for (glm::vec3& n : m_.normal) n = glm::length(n) > 1e-12f ? glm::normalize(n) : glm::vec3(0, 1, 0);
  }

 private:
  void vertex(glm::vec3 p, const Influence& f) {
    m_.position.push_back(p);
    std::array<std::uint8_t, 4> j{};
    glm::vec4 w{0.0f};
    float sum = 0.0f;
    for (int i = 0; i < f.n; ++i) sum += f.w[static_cast<std::size_t>(i)].second;
    for (int i = 0; i < f.n; ++i) {
      j[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(index(f.w[static_cast<std::size_t>(i)].first));
      w[i] = f.w[static_cast<std::size_t>(i)].second / sum;
    }
    m_.joints.push_back(j);
    m_.weights.push_back(w);
  }

  BodyMesh& m_;
};

// Where the parts are: the rest pose's joints and the height.
struct Frame {
  float h;
  WorldPose rest;
  glm::vec3 at(Joint j) const { return rest.position[index(j)]; }
};

// Pelvis to shoulders, an elliptical section at each height (fractions of H:
// height, half-width, half-depth, forward shift), weighted along the spine.
void torso(Builder& b, const Frame& f) {
  const float h = f.h;
  const Chain spine{{Joint::Hips, Joint::Spine, Joint::Spine1, Joint::Spine2, Joint::Neck},
                    {0.0f, f.at(Joint::Spine).y, f.at(Joint::Spine1).y, f.at(Joint::Spine2).y, f.at(Joint::Neck).y},
                    {0.0f, 0.02f * h, 0.025f * h, 0.025f * h, 0.02f * h}};
  struct Section {
    float y, rx, rz, z;
  };
  static constexpr Section kSections[] = {
      {0.455f, 0.0f, 0.0f, 0.0f},       {0.468f, 0.070f, 0.048f, 0.0f},   {0.500f, 0.100f, 0.062f, 0.0f},
      {0.530f, 0.098f, 0.060f, 0.0f},   {0.560f, 0.090f, 0.056f, 0.0f},   {0.600f, 0.080f, 0.054f, 0.002f},
      {0.650f, 0.085f, 0.057f, 0.004f}, {0.700f, 0.094f, 0.064f, 0.006f}, {0.750f, 0.100f, 0.065f, 0.005f},
      {0.790f, 0.102f, 0.060f, 0.0f},   {0.818f, 0.094f, 0.054f, -0.004f}, {0.836f, 0.064f, 0.044f, -0.006f},
      {0.846f, 0.034f, 0.034f, -0.008f}, {0.850f, 0.0f, 0.0f, -0.008f}};
  std::vector<Ring> rings;
  std::vector<float> at;
  for (const Section& s : kSections) {
    rings.push_back({glm::vec3(0.0f, s.y, s.z) * h, s.rx * h, s.rz * h, spine.at(s.y * h)});
    at.push_back(s.y * h);
  }
  // Up the body; side +X, so across = Y × X = -Z.
  b.sweep(BodyRegion::Clothes, densified(rings, at, spine, kRingStep * h), {0, 1, 0}, {1, 0, 0});
}

void neck_and_head(Builder& b, const Frame& f) {
  const float h = f.h;
  const glm::vec3 head = f.at(Joint::Head);
  const Chain neck{{Joint::Spine2, Joint::Neck, Joint::Head},
                   {0.0f, f.at(Joint::Neck).y, head.y},
                   {0.0f, 0.02f * h, 0.012f * h}};
  std::vector<Ring> rings;
  std::vector<float> at;
  for (float y : {0.800f, 0.885f}) {
    rings.push_back({glm::vec3(0.0f, y * h, (y > 0.85f ? -0.012f : -0.006f) * h), 0.029f * h, 0.031f * h, neck.at(y * h)});
    at.push_back(y * h);
  }
  b.sweep(BodyRegion::Skin, densified(rings, at, neck, kRingStep * h), {0, 1, 0}, {1, 0, 0});

  // The skull: an ellipsoid from the chin (the Head joint's height) to the
  // crown (the body's height), 15 cm wide and 18 cm deep at 1.75 m, the jaw
  // narrower and the chin forward. Below the mouth the face turns with the
  // jaw.
  const float cy = 0.5f * (head.y + h), ry = 0.5f * (h - head.y);
  const float mouth = head.y + 0.022f * h;
  std::vector<Ring> skull;
  constexpr int kSteps = 18;
  for (int k = 0; k <= kSteps; ++k) {
    const float a = kPi * static_cast<float>(k) / kSteps;  // from the chin's pole up
    const float s = (k == 0 || k == kSteps) ? 0.0f : std::sin(a);
    const float y = cy - ry * std::cos(a);
    const float low = 1.0f - smoothstep01((y - head.y) / (0.06f * h));  // 1 at the chin
    const float narrow = 1.0f - 0.15f * low;
    const float z = head.z + (0.004f + 0.022f * low) * h;
    Influence w;
    const float jaw_share = smoothstep01((mouth - y) / (0.012f * h));
    w.add(Joint::Head, 1.0f - jaw_share);
    w.add(Joint::Jaw, jaw_share);
    skull.push_back({glm::vec3(0.0f, y, z), 0.043f * h * s * narrow, 0.050f * h * s * (1.0f - 0.1f * low), w});
  }
  b.sweep(BodyRegion::Skin, skull, {0, 1, 0}, {1, 0, 0});

  // The nose, from the bridge between the eyes to its tip, 1.5 cm proud of the face.
  std::vector<Ring> nose;
  struct NoseRing {
    float z, y, rx, ry;
  };
  static constexpr NoseRing kNose[] = {{0.046f, 0.054f, 0.005f, 0.012f},
                                       {0.054f, 0.046f, 0.006f, 0.008f},
                                       {0.059f, 0.040f, 0.005f, 0.004f},
                                       {0.062f, 0.039f, 0.0f, 0.0f}};
  for (const NoseRing& r : kNose)
    nose.push_back({glm::vec3(head.x, head.y + r.y * h, head.z + r.z * h), r.rx * h, r.ry * h, only(Joint::Head)});
  b.sweep(BodyRegion::Skin, nose, {0, 0, 1}, {1, 0, 0});
}

// An eyeball facing +Z (its joint's forward) with the iris and pupil as
// zones about its axis, and the upper lid over it: a cap about +Y on its own
// joint, its edge 25° above the eye's axis when open (pose_job.cpp turns it
// down by 80° to shut).
void eye(Builder& b, const Frame& f, Joint eye_joint, Joint lid_joint, float radius) {
  const glm::vec3 c = f.at(eye_joint);
  const glm::vec3 z{0, 0, 1}, x{1, 0, 0}, y{0, 1, 0};
  auto on_eye = [&](glm::vec3) { return only(eye_joint); };
  const float pupil = 10.0f * kDegToRad, iris = 32.0f * kDegToRad;
  b.zone(BodyRegion::Pupil, c, z, y, radius, radius, radius, 0.0f, pupil, 2, on_eye);
  b.zone(BodyRegion::Iris, c, z, y, radius, radius, radius, pupil, iris, 4, on_eye);
  b.zone(BodyRegion::Sclera, c, z, y, radius, radius, radius, iris, kPi, 12, on_eye);
  const float lid = 1.1f * radius;
  b.zone(BodyRegion::Skin, f.at(lid_joint), y, x, lid, lid, lid, 0.0f, 65.0f * kDegToRad, 8,
         [&](glm::vec3) { return only(lid_joint); });
}

// Shoulder to wrist, then the palm, four fingers and the thumb (thumbs
// toward +Z in the T-pose, the palm down), along sx · X.
void arm_and_hand(Builder& b, const Frame& f, bool left) {
  const float h = f.h, sx = left ? 1.0f : -1.0f;
  const Joint clav = left ? Joint::LeftShoulder : Joint::RightShoulder;
  const Joint arm = left ? Joint::LeftArm : Joint::RightArm;
  const Joint fore = left ? Joint::LeftForeArm : Joint::RightForeArm;
  const Joint hand = left ? Joint::LeftHand : Joint::RightHand;
  const glm::vec3 sh = f.at(arm), wrist = f.at(hand);
  // s: distance out from the body's midline, metres.
  const Chain chain{{clav, arm, fore, hand},
                    {0.0f, std::abs(sh.x), std::abs(f.at(fore).x), std::abs(wrist.x)},
                    {0.0f, 0.025f * h, 0.03f * h, 0.012f * h}};
  const glm::vec3 axis{sx, 0, 0};
  struct Section {
    float x, ry, rz;
  };
  static constexpr Section kArm[] = {
      {0.062f, 0.0f, 0.0f},     {0.068f, 0.017f, 0.018f}, {0.078f, 0.025f, 0.026f}, {0.092f, 0.028f, 0.029f},
      {0.120f, 0.028f, 0.028f},
      {0.180f, 0.026f, 0.026f}, {0.250f, 0.022f, 0.022f}, {0.286f, 0.021f, 0.022f}, {0.320f, 0.022f, 0.024f},
      {0.380f, 0.018f, 0.020f}, {0.425f, 0.012f, 0.018f}, {0.436f, 0.0f, 0.0f}};
  std::vector<Ring> rings;
  std::vector<float> at;
  for (const Section& s : kArm) {
    rings.push_back({glm::vec3(sx * s.x * h, sh.y, sh.z), s.ry * h, s.rz * h, chain.at(s.x * h)});
    at.push_back(s.x * h);
  }
  // side +Y: across = axis × Y = ±Z.
  b.sweep(BodyRegion::Clothes, densified(rings, at, chain, kRingStep * h), axis, {0, 1, 0});

  // The palm: 9 cm wide at the knuckles and 2 cm thick at 1.75 m.
  const float wx = std::abs(wrist.x) / h;
  static constexpr Section kPalm[] = {{-0.004f, 0.0f, 0.0f},   {0.0f, 0.010f, 0.019f},  {0.018f, 0.012f, 0.024f},
                                      {0.048f, 0.011f, 0.026f}, {0.058f, 0.008f, 0.025f}, {0.063f, 0.0f, 0.0f}};
  std::vector<Ring> palm;
  std::vector<float> palm_at;
  for (const Section& s : kPalm) {
    palm.push_back({glm::vec3(sx * (wx + s.x) * h, wrist.y, wrist.z), s.ry * h, s.rz * h, chain.at((wx + s.x) * h)});
    palm_at.push_back((wx + s.x) * h);
  }
  b.sweep(BodyRegion::Skin, densified(palm, palm_at, chain, 0.5f * kRingStep * h), axis, {0, 1, 0});

  // Fingers (index next to the thumb): where each leaves the palm across it
  // (z, fractions of H) and how long it is; a tube tapering to a round tip.
  struct Finger {
    float z, length;
  };
  static constexpr Finger kFingers[] = {{0.017f, 0.046f}, {0.006f, 0.052f}, {-0.005f, 0.049f}, {-0.016f, 0.038f}};
  auto tube = [&](glm::vec3 from, glm::vec3 dir, float length, float r0, float r1) {
    std::vector<Ring> t;
    t.push_back({from - dir * (0.3f * r0), 0.0f, 0.0f, only(hand)});
    for (float u : {0.0f, 0.5f, 0.85f})
      t.push_back({from + dir * (u * length), (r0 + (r1 - r0) * u), (r0 + (r1 - r0) * u), only(hand)});
    t.push_back({from + dir * (0.95f * length), 0.8f * r1, 0.8f * r1, only(hand)});
    t.push_back({from + dir * length, 0.0f, 0.0f, only(hand)});
    const glm::vec3 side = std::abs(dir.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::normalize(glm::cross(dir, glm::vec3(0, 1, 0)));
    b.sweep(BodyRegion::Skin, t, dir, side);
  };
  for (const Finger& fi : kFingers)
    tube(glm::vec3(sx * (wx + 0.056f) * h, wrist.y - 0.001f * h, wrist.z + fi.z * h), axis, fi.length * h,
         0.0050f * h, 0.0042f * h);
  // The thumb leaves the palm's edge near the wrist, forward (+Z) and out.
  tube(glm::vec3(sx * (wx + 0.012f) * h, wrist.y - 0.004f * h, wrist.z + 0.020f * h),
       glm::normalize(glm::vec3(sx * 0.62f, -0.15f, 0.77f)), 0.046f * h, 0.0062f * h, 0.0050f * h);
}

// Hip to ankle, then the foot from the heel to the toe tip on the floor.
void leg_and_foot(Builder& b, const Frame& f, bool left) {
  const float h = f.h;
  const Joint up = left ? Joint::LeftUpLeg : Joint::RightUpLeg;
  const Joint leg = left ? Joint::LeftLeg : Joint::RightLeg;
  const Joint foot = left ? Joint::LeftFoot : Joint::RightFoot;
  const Joint toe = left ? Joint::LeftToeBase : Joint::RightToeBase;
  const glm::vec3 hip = f.at(up), ankle = f.at(foot);
  // s: depth below the Hips' height, metres.
  const float top = f.at(Joint::Hips).y;
  const Chain chain{{Joint::Hips, up, leg, foot},
                    {-1.0f, 0.02f * h, top - f.at(leg).y, top - ankle.y},
                    {0.0f, 0.02f * h, 0.03f * h, 0.015f * h}};
  struct Section {
    float y, rx, rz;
  };
  static constexpr Section kLeg[] = {
      {0.505f, 0.0f, 0.0f},     {0.500f, 0.046f, 0.050f}, {0.480f, 0.051f, 0.055f}, {0.420f, 0.046f, 0.049f},
      {0.360f, 0.040f, 0.043f}, {0.300f, 0.032f, 0.034f}, {0.270f, 0.030f, 0.032f}, {0.220f, 0.033f, 0.036f},
      {0.160f, 0.027f, 0.029f}, {0.100f, 0.020f, 0.021f}, {0.055f, 0.018f, 0.020f}, {0.045f, 0.0f, 0.0f}};
  std::vector<Ring> rings;
  std::vector<float> at;
  for (const Section& s : kLeg) {
    rings.push_back({glm::vec3(hip.x, s.y * h, hip.z), s.rx * h, s.rz * h, chain.at(top - s.y * h)});
    at.push_back(top - s.y * h);
  }
  // Down the leg, side +X: across = -Y × X = +Z.
  b.sweep(BodyRegion::Clothes, densified(rings, at, chain, kRingStep * h), {0, -1, 0}, {1, 0, 0});

  const Chain sole{{foot, toe}, {-1.0f, f.at(toe).z - ankle.z}, {0.0f, 0.012f * h}};
  struct FootRing {
    float z, y, rx, ry;
  };
  static constexpr FootRing kFoot[] = {{-0.032f, 0.025f, 0.0f, 0.0f},     {-0.025f, 0.026f, 0.020f, 0.024f},
                                       {0.000f, 0.030f, 0.024f, 0.030f},  {0.030f, 0.025f, 0.028f, 0.024f},
                                       {0.065f, 0.016f, 0.030f, 0.016f},  {0.090f, 0.013f, 0.027f, 0.012f},
                                       {0.102f, 0.012f, 0.018f, 0.008f},  {0.106f, 0.012f, 0.0f, 0.0f}};
  std::vector<Ring> shoe;
  std::vector<float> shoe_at;
  for (const FootRing& r : kFoot) {
    shoe.push_back({glm::vec3(ankle.x, r.y * h, ankle.z + r.z * h), r.rx * h, r.ry * h, sole.at(r.z * h)});
    shoe_at.push_back(r.z * h);
  }
  // Forward, side +X: across = Z × X = +Y.
  b.sweep(BodyRegion::Shoes, densified(shoe, shoe_at, sole, 0.5f * kRingStep * h), {0, 0, 1}, {1, 0, 0});
}

}  // namespace

const char* region_name(BodyRegion r) {
  switch (r) {
    case BodyRegion::Clothes: return "clothes";
    case BodyRegion::Skin: return "skin";
    case BodyRegion::Shoes: return "shoes";
    case BodyRegion::Sclera: return "sclera";
    case BodyRegion::Iris: return "iris";
    case BodyRegion::Pupil: return "pupil";
    case BodyRegion::Count: break;
  }
  return "";
}

BodyMesh body_mesh(const Skeleton& skeleton) {
  BodyMesh m;
  Frame f{skeleton.height, {}};
  forward_kinematics(skeleton, rest_pose(skeleton), f.rest);
  m.bind = f.rest.position;
  Builder b(m);
  torso(b, f);
  neck_and_head(b, f);
  eye(b, f, Joint::LeftEye, Joint::LeftEyelid, skeleton.eye_radius);
  eye(b, f, Joint::RightEye, Joint::RightEyelid, skeleton.eye_radius);
  for (bool left : {true, false}) {
    arm_and_hand(b, f, left);
    leg_and_foot(b, f, left);
  }
  b.finish_normals();
  return m;
}

void skin_vertices(const BodyMesh& mesh, const WorldPose& pose, std::vector<glm::vec3>& out) {
  out.resize(mesh.position.size());
  for (std::size_t v = 0; v < mesh.position.size(); ++v) {
    glm::vec3 p{0.0f};
    for (int k = 0; k < 4; ++k) {
      const float w = mesh.weights[v][k];
      if (w <= 0.0f) continue;
      const std::size_t j = mesh.joints[v][static_cast<std::size_t>(k)];
      p += w * (pose.position[j] + pose.orientation[j] * (mesh.position[v] - mesh.bind[j]));
    }
    out[v] = p;
  }
}

}  // namespace vh::motion
