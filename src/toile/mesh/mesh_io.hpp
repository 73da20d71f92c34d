#pragma once
// Mesh files in and out: bodies (and any other surface) read from the formats
// that 3D tools write, brought to Toile's frame (metres, y up, outward
// winding) and checked for holes and flipped triangles; finished meshes (the
// body and the draped garment) written as glTF binary and Wavefront OBJ for
// viewers and DCC tools. Formats: docs/formats/mesh-import.md and
// docs/formats/gltf-obj-output.md.
//
// Reading goes through Assimp, which knows the formats; writing is done by
// hand because the two written formats are simple and Toile needs exact
// control over their content (see the output format page for why not
// Assimp's glTF exporter).

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

/// The length unit of a file's coordinates. kAuto guesses it from the size.
enum class LengthUnit { kAuto, kMetre, kCentimetre, kMillimetre };

/// A file's up axis (positive axes only). kAuto takes the axis along which
/// the bounding box is longest: a standing body is taller than it is wide.
enum class UpAxis { kAuto, kX, kY, kZ };

/// How to interpret a file's coordinates.
struct ImportOptions {
  LengthUnit unit = LengthUnit::kAuto;
  UpAxis up = UpAxis::kAuto;
};

/// Topology and orientation findings (counts over position-welded edges).
struct MeshCheck {
  int boundary_edges = 0;      ///< edges with one triangle: holes
  int non_manifold_edges = 0;  ///< edges with 3+ triangles
  int inconsistent_edges = 0;  ///< edges whose two triangles run the same way (flipped neighbours)
  int components = 0;          ///< connected pieces
  double signed_volume_m3 = 0.0;  ///< < 0: the winding is inward (normals flipped)
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
};

/// The topology and orientation of `mesh` (positions in m). Vertices at the
/// same place (within 1e-9 of the bounding box diagonal: copies of one
/// vertex, not merely close ones) count as one, so a mesh split at uv seams
/// is checked as the surface it is. Triangles that
/// collapse to a point or a line by this welding are left out of the edge
/// counts. Pieces are connected through shared (welded) vertices. The
/// volume is the divergence-theorem sum over triangles of p0·(p1×p2)/6,
/// taken about the bounding box centre, in m³; it means a volume only for
/// a closed mesh, but its sign tells the winding of a body with small holes
/// too.
MeshCheck check_mesh(const TriangleMesh& mesh);

/// Human-readable warnings for a check ("12 boundary edges: the surface has
/// holes", ...); empty when clean (closed, consistent, one piece, positive
/// volume).
std::vector<std::string> mesh_warnings(const MeshCheck& check);

/// A mesh read from a file and brought to Toile's frame.
struct ImportedMesh {
  TriangleMesh mesh;  ///< metres, y up; vertices welded by position; normals computed; no uvs
  double metres_per_unit = 1.0;  ///< the scale applied (file units → m)
  /// Applied after scaling: file axes → y up (a proper rotation, det +1).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  MeshCheck check;  ///< of `mesh`, after any flip of the winding
  /// From mesh_warnings, plus what the import guessed or changed ("units
  /// guessed: decimetres from a height of 16.7", "the winding was inward:
  /// flipped", dropped degenerate triangles).
  std::vector<std::string> warnings;
};

/// Reads OBJ, glTF/GLB, FBX, PLY, STL, DAE (anything Assimp reads) with node
/// transforms applied, every mesh of the file merged, triangulated,
/// degenerate triangles dropped, vertices welded by position (within 1e-9 of
/// the bounding box diagonal, as check_mesh) so the topology is the
/// surface's.
///
/// Auto units: the power of ten (m, dm, cm, mm) that makes the longest
/// extent (a person's height, or a T-pose's arm span) a plausible human size
/// (0.5–2.6 m); metres, with a warning, when
/// none does. Auto up: the longest extent. A z-up file turns by −90° about x
/// (x, y, z) → (x, z, −y), an x-up file by +90° about z (x, y, z) → (−y, x, z),
/// so a z-up body that faces −y (Blender's front) faces +z.
/// If the winding is inward (negative volume) it is flipped and a warning
/// says so. Throws InputError naming the file for missing or unreadable
/// files, files with no triangles, or non-finite coordinates.
ImportedMesh import_mesh(const std::filesystem::path& file, const ImportOptions& options = {});

/// A mesh to export, with its name and look.
struct NamedMesh {
  std::string name;                                 ///< e.g. "body", "garment"
  TriangleMesh mesh;                                ///< m; normals and uvs exported when present
  Eigen::Vector4d base_colour{0.8, 0.8, 0.8, 1.0};  ///< linear RGBA, glTF material baseColorFactor
  bool double_sided = false;                        ///< cloth: true
};

/// Writes glTF 2.0 binary (.glb): one node + mesh + material per NamedMesh,
/// float32 attributes (POSITION in m, NORMAL, TEXCOORD_0 with v flipped to
/// glTF's top-left origin), uint32 indices, POSITION accessor min/max set.
/// Atomic write; throws OutputError naming the file when it cannot be
/// written, InputError when a mesh is invalid (validate_mesh) or has no
/// triangles.
void write_glb(const std::filesystem::path& file, std::span<const NamedMesh> meshes);

/// Writes Wavefront OBJ (no .mtl): `o <name>` per mesh, then its v, vt, vn
/// and f lines; positions in m with 9 significant digits, independent of the
/// locale. Atomic write; throws like write_glb.
void write_obj(const std::filesystem::path& file, std::span<const NamedMesh> meshes);

}  // namespace toile
