#pragma once
// The agent's body as one skinned triangle mesh, generated from its skeleton:
// torso, neck, head with a nose and a jaw, eyeballs with iris and pupil,
// upper eyelids, arms, hands with four fingers and a thumb, legs and feet.
// Every vertex is bound to up to four joints with weights that sum to 1 and
// blend smoothly across each joint (linear blend skinning), so the mesh bends
// at the elbows, knees and spine instead of breaking into rigid pieces.
//
// Frame: the rest (T-) pose of skeleton.h standing at the origin (the root at
// skeleton.offset[Hips]), metres, Y up, facing +Z; the crown at y = height,
// the soles at y = 0. Proportions are fractions of height (Winter's figures,
// as skeleton.h; breadths from Winter Table 4.1 circumferences / 2π).
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "vh/motion/skeleton.h"

namespace vh::motion {

// What a triangle shows, for its material: clothes in the agent's colour,
// bare skin (face, neck, hands, lids), shoes, and the eye's three parts.
enum class BodyRegion : std::uint8_t { Clothes, Skin, Shoes, Sclera, Iris, Pupil, Count };
constexpr std::size_t kBodyRegionCount = static_cast<std::size_t>(BodyRegion::Count);
// "clothes", "skin", "shoes", "sclera", "iris", "pupil".
const char* region_name(BodyRegion r);

struct BodyMesh {
  std::vector<glm::vec3> position;  // rest pose, metres
  std::vector<glm::vec3> normal;    // unit, outward
  // Up to four joints per vertex (Joint indices) and their weights, in [0, 1]
  // and summing to 1; unused slots have weight 0 and joint 0.
  std::vector<std::array<std::uint8_t, 4>> joints;
  std::vector<glm::vec4> weights;
  // Triangles (three vertex indices each, counter-clockwise seen from
  // outside) by region.
  std::array<std::vector<std::uint32_t>, kBodyRegionCount> triangles;
  // Each joint's rest position in the mesh's frame (the bind pose; every
  // joint's rest orientation is the identity): what the glTF skin's inverse
  // bind matrices undo.
  std::array<glm::vec3, kJointCount> bind{};
};

// The mesh of a body with this skeleton (its height sets every size).
// Deterministic: the same skeleton gives the same mesh.
BodyMesh body_mesh(const Skeleton& skeleton);

// The mesh's vertices posed (linear blend skinning): each vertex moved by
// its joints' transforms from the bind pose to `pose`, weighted. out is
// resized to the vertex count.
void skin_vertices(const BodyMesh& mesh, const WorldPose& pose, std::vector<glm::vec3>& out);

}  // namespace vh::motion
