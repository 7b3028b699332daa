#pragma once
// BVH (Biovision hierarchy) export and import of one agent's motion.
//
// Layout written: HIERARCHY with every vhuman joint (BVH/Mixamo names) in
// depth-first order, offsets in metres (the scene unit; importers such as
// Blender take a scale), an End Site at every leaf (eyes: 3 cm ahead, hands:
// fingertips, toes: tip). The root has 6 channels "Xposition Yposition
// Zposition Zrotation Xrotation Yrotation", every other joint 3 rotation
// channels "Zrotation Xrotation Yrotation": rotation = Rz · Rx · Ry (ZXY, as in
// the CMU and most mocap files), angles in degrees, local to the parent, from
// the rest (T-) pose. The root OFFSET is the rest root position and the root's
// position channels are the absolute world position (as Blender reads them).
// MOTION then gives "Frames:", "Frame Time:" and one line of numbers per frame.
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vh/motion/skeleton.h"

namespace vh::io {

// The text of a BVH file. fps > 0.
std::string bvh_text(const motion::Skeleton& skeleton, std::span<const motion::Pose> frames, float fps);

// Writes bvh_text to path atomically ("<path>.tmp", then rename). Throws
// std::runtime_error naming the path if it cannot be written.
void write_bvh(const std::string& path, const motion::Skeleton& skeleton,
               std::span<const motion::Pose> frames, float fps);

// Fills out with the poses [first, first + out.size()) of a track.
using PoseReader = std::function<void(std::size_t first, std::span<motion::Pose> out)>;
// The same file from `frames` poses read a block at a time and streamed to
// the file, so a long run's BVH is never whole in memory.
void write_bvh(const std::string& path, const motion::Skeleton& skeleton, std::size_t frames,
               const PoseReader& poses, float fps);

struct BvhMotion {
  motion::Skeleton skeleton;  // offsets and parents from the file; height and
                              // limits from the head's rest height (chin at 0.870 H)
  float fps = 0.0f;
  std::vector<motion::Pose> frames;
};

// Parses BVH text in the vhuman skeleton (every joint, vhuman parents; any
// rotation channel order; position channels on the root only). Throws
// vh::InputError at file:line:column naming what was expected.
BvhMotion parse_bvh(std::string_view text, const std::string& file);
// Reads and parses a file; a missing file is an InputError too.
BvhMotion read_bvh(const std::string& path);

}  // namespace vh::io
