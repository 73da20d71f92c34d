#pragma once
// The body a garment is draped on: its mesh in the simulation frame (metres,
// y up, facing +z), its landmarks, and the way back to the body file's own
// axes for export. And body anchors: points fixed in the local frame of a
// body triangle, which is how constraint points hold on to the body (issue 4).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "toile/avatar/landmarks.hpp"
#include "toile/mesh/mesh_io.hpp"
#include "toile/mesh/triangle_mesh.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {

struct DrapeBody {
  std::string source;  ///< the body file, or "avatar <size>"
  TriangleMesh mesh;   ///< m, y up: the simulation frame
  Landmarks landmarks;
  /// From the simulation frame to the body file's own axes (still metres):
  /// the inverse of the import's rotation.
  Eigen::Matrix3d to_file_axes = Eigen::Matrix3d::Identity();
  std::vector<std::string> warnings;  ///< the import's findings (holes, guessed units, …)
};

/// How a body file's front is taken.
enum class Facing {
  kAuto,    ///< found from the body (where its feet point): turned to face +z
  kAsFile,  ///< as the file has it (after its up axis is brought to y)
};

/// Imports a body file (import_mesh) and stands it y up, facing +z: with
/// `options.up` auto, its up axis found from the body (standing_frame), not
/// from its longest extent; its facing found unless `facing` says as the
/// file has it. Then finds its landmarks, given those of a landmark side
/// file first (its points in metres, in the body file's own axes; a
/// landmark the finders cannot find may be given there). Throws InputError
/// naming the file.
DrapeBody load_body(const std::filesystem::path& file, const ImportOptions& options = {},
                    const std::optional<std::filesystem::path>& landmark_file = std::nullopt,
                    Facing facing = Facing::kAuto);

/// The built-in avatar of a named size (avatar_sizes()) with its landmarks.
DrapeBody avatar_body(std::string_view size);

/// The measurements (cm) to draft a built-in sample garment to for this body
/// (make_sample_garment), as a made-to-measure draft takes them from the
/// landmarks: bust the larger of the bust and chest girths (a bodice must
/// pass round both), waist and hip girths, neck girth, shoulder width
/// over the back between the shoulder points, lengths from the landmarks'
/// heights (from the shoulder line's end at the neck: the waist length, the
/// shoulder slope to the shoulder points, clamped to 1–8 cm, and the
/// armhole, 2 cm below the armpit).
/// The upper arm's girth is the fuller arm's; on a body whose arms were not
/// measured (a dress form, its elbows and wrists given) the standard
/// block's, graded with the bust.
/// InputError when a landmark it needs is missing (a side file may drop none).
Measurements body_measurements(const DrapeBody& body);

/// A point fixed in the local frame of a body triangle: barycentric
/// coordinates on it, then a distance along its normal (m). It moves with
/// the triangle if the body is posed.
struct BodyAnchor {
  int triangle = 0;
  Eigen::Vector3d barycentric = Eigen::Vector3d(1.0, 0.0, 0.0);
  double normal_offset = 0.0;
};

/// The anchor at the point of `body` nearest to `point` (m), lifted by
/// `normal_offset` (m) along that triangle's normal.
BodyAnchor anchor_near(const TriangleMesh& body, const Eigen::Vector3d& point,
                       double normal_offset);

/// Where an anchor is (m).
Eigen::Vector3d anchor_position(const TriangleMesh& body, const BodyAnchor& anchor);

}  // namespace toile
