#pragma once
// scene.glb: the run as one glTF 2.0 binary (docs/outputs.md).
//
// What it holds:
// - every object of the world as it was when recording began, a mesh built from
//   its shape (box, UV sphere, cylinder, capsule; an OBJ mesh object is written
//   as its bounding box) with a matte material of its colour, placed at its base
//   centre and yaw; objects that move (carried, scripted) get translation and
//   rotation channels, removed ones a step to scale 0;
// - each agent as a node hierarchy named like the BVH joints (Hips … Toes), the
//   Hips translated to the root each tick and every joint rotated (local, from
//   the rest T-pose), with a rigid segmented body: one tapered mesh per bone,
//   a child of the bone's joint, in the agent's colour. An agent who enters late
//   is at scale 0 until then.
// One animation, "run", samples every recorded tick (LINEAR; STEP for
// appearance). Units metres, Y up, +Z forward: glTF's own conventions.
//
// Memory: the samples wait in temporary files past a few MiB (a 1-hour
// 2-agent run's are about 180 MB), and write() streams them into the glb, so
// what a run holds does not grow with its length.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/motion/skeleton.h"
#include "vh/world/world.h"

namespace vh::io {

// One agent at one tick.
struct GltfAgentFrame {
  std::string name;
  const motion::Skeleton* skeleton = nullptr;  // the agent's; must stay the same
  const motion::Pose* pose = nullptr;
  glm::vec3 color{0.3f, 0.4f, 0.7f};  // linear RGB in [0, 1]
};

class GltfRecorder {
 public:
  // Captures the world's objects as they are now. fps > 0: the sampling rate.
  GltfRecorder(const world::World& world, float fps);
  ~GltfRecorder();
  GltfRecorder(const GltfRecorder&) = delete;
  GltfRecorder& operator=(const GltfRecorder&) = delete;

  // Records one tick: the objects' transforms and each agent's pose. An agent
  // first seen now starts its track here.
  void sample(const world::World& world, std::span<const GltfAgentFrame> agents);
  std::size_t frame_count() const;
  // The poses recorded for the agent `name`, one a tick from its first (the
  // BVH writer's input too, so a run keeps them once): how many (0 if never
  // seen), and [first, first + out.size()) of them. read_poses throws
  // std::out_of_range past the end.
  std::size_t pose_count(const std::string& name) const;
  void read_poses(const std::string& name, std::size_t first, std::span<motion::Pose> out) const;

  // The GLB bytes. Same samples ⇒ same bytes.
  std::vector<std::uint8_t> glb() const;
  // Writes the same bytes atomically, streamed: the per-tick channels go from
  // the samples to the file a block at a time. Throws std::runtime_error
  // naming the path (also for a scene past the glb format's 4 GiB).
  void write(const std::string& path) const;

 private:
  struct Impl;
  // Receives the GLB as pieces: n bytes at offset. Every byte up to the end
  // is given once.
  using Output = std::function<void(std::uint64_t offset, const void* data, std::size_t n)>;
  void serialise(const Output& out) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vh::io
