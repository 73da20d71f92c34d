#pragma once
// Which way a standing body stands in its file: its up axis (and which end
// is the head), and which way it faces, found from the body itself, so that
// any body — y up or z up, facing +z or −z, T-posed arms longer than it is
// tall — is draped standing, facing +z. The cues are a human's:
// - across the body it is a mirror image (left and right), along its
//   height it is not (a head at one end, two feet at the other): of the two
//   longest extents, the less mirror-symmetric is the height;
// - the feet are apart (the lowest slice is two blobs, the top of the head
//   one), else the body's surface lies mostly above its middle (torso, arms,
//   head against two legs);
// - the feet point forward (the soles reach farther in front of the shins
//   than behind them), else the face does (the nose).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

struct BodyFrame {
  /// Applied to the mesh's positions: the body stands y up, facing +z.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  std::vector<std::string> notes;  ///< what was decided and why, when it turned the body
};

/// The rotation that stands `mesh` (any scale) y up and facing +z. With
/// `find_up` false its y axis is taken as up and only the facing is found
/// (a turn about y). InputError for an empty mesh.
BodyFrame standing_frame(const TriangleMesh& mesh, bool find_up = true);

}  // namespace toile
