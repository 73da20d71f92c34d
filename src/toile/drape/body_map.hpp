#pragma once
// Carries points from one body to another through the landmarks of both,
// part by part, so that a pattern placed for one body lands on another: on
// the torso, heights follow the landmarks' levels (ankles, knees, crotch,
// hips, waist, underbust, bust, armpits, shoulders, neck) piecewise
// linearly, and across the torso a point keeps its place relative to the
// sections' centre, width and front and back depths; a limb turns about its
// root (shoulder joint, hip joint) from the one body's direction to the
// other's.

#include <vector>

#include <Eigen/Core>

#include "toile/avatar/landmarks.hpp"
#include "toile/drape/body_parts.hpp"

namespace toile {

class BodyMap {
 public:
  /// InputError naming the landmark when either body lacks one the
  /// skeleton needs (body_skeleton), or when fewer than two of the levels
  /// rise on both bodies.
  BodyMap(const Landmarks& from, const Landmarks& to);

  /// Where a point by the torso of `from` lies by the torso of `to`.
  Eigen::Vector3d torso(const Eigen::Vector3d& p) const;

  /// The least rotation taking the part's first segment (upper arm, thigh)
  /// on `from` to that on `to`; the identity for the torso and head.
  Eigen::Matrix3d turn(BodyPart part) const;

  /// A point by a limb of `from`, turned with it about its root onto `to`.
  Eigen::Vector3d limb(BodyPart part, const Eigen::Vector3d& p) const;

  const BodySkeleton& from_skeleton() const { return from_skeleton_; }
  const BodySkeleton& to_skeleton() const { return to_skeleton_; }

 private:
  struct Level {
    double from_y, to_y;
  };
  // A torso section on both bodies: its height on `from`, its centre (x, z)
  // on each, and the ratios to-over-from of its width and front and back
  // depths.
  struct Section {
    double from_y, to_y;
    Eigen::Vector2d from_centre, to_centre;
    double width = 1, front = 1, back = 1;
  };
  double height_on_to(double from_y) const;
  Section section_at(double from_y) const;

  BodySkeleton from_skeleton_, to_skeleton_;
  std::vector<Level> levels_;
  std::vector<Section> sections_;
};

}  // namespace toile
