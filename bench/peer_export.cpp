// Toile's half of the side-by-side benchmark with Blender's cloth (issue 4;
// docs/benchmarks.md, "Blender cloth (peer)"). Writes, for one garment on one
// body, what bench/blender_drape.py needs to drape the same cloth in Blender:
//
//   OUT_DIR/body.obj     the body in the simulation frame (m, y up, facing +z)
//   OUT_DIR/garment.obj  the placed, unsewn garment: one vertex per particle,
//                        its grid cells as quads (the rest as triangles) and
//                        each seam pair as a line element `l a b`, which
//                        Blender imports as a loose edge = a sewing spring
//   OUT_DIR/setup.json   particle and seam counts, the flat rest shape,
//                        constraint points, fabric and solver numbers
//
// and then drapes the same garment with Toile's drape() in this process and
// writes OUT_DIR/toile.json (the drape report, timings included).
//
// Quads, not triangles: Blender puts shear springs only across the diagonals
// of polygons with more than three corners (cloth_build_springs); on a
// triangle mesh the cell diagonal would become a structural spring, as stiff
// in shear as in stretch. Toile's cells have two shear springs, which is
// what Blender builds for a quad.

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "toile/drape/body.hpp"
#include "toile/drape/drape.hpp"
#include "toile/drape/drape_output.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/mesh/mesh_io.hpp"
#include "toile/pattern/pattern_file.hpp"
#include "toile/pattern/sample_garments.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace toile {
namespace {

struct Options {
  std::filesystem::path out_dir;
  double grid_cm = 2.0;
  std::string garment = "sleeveless_dress";  // a sample name or a pattern file
  std::filesystem::path body = TOILE_PEER_DEFAULT_BODY;
  std::string fabric = "cotton_shirting";
  int threads = 2;  // as Blender's -t 2
};

constexpr const char* kUsage =
    "usage: peer_export OUT_DIR [--grid CM] [--garment NAME|FILE] [--body FILE]\n"
    "                   [--fabric PRESET] [--threads N]\n";

double parse_number(const std::string& flag, const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw InputError(flag + ": '" + text + "' is not a number");
  }
  return value;
}

Options parse_options(int argc, char** argv) {
  Options options;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0].starts_with("-")) throw InputError(kUsage);
  options.out_dir = args[0];
  for (std::size_t i = 1; i < args.size(); i += 2) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) throw InputError(flag + " needs a value\n" + kUsage);
    const std::string& value = args[i + 1];
    if (flag == "--grid") {
      options.grid_cm = parse_number(flag, value);
    } else if (flag == "--garment") {
      options.garment = value;
    } else if (flag == "--body") {
      options.body = value;
    } else if (flag == "--fabric") {
      options.fabric = value;
    } else if (flag == "--threads") {
      options.threads = static_cast<int>(parse_number(flag, value));
    } else {
      throw InputError("unknown option '" + flag + "'\n" + kUsage);
    }
  }
  if (!(options.grid_cm > 0.0)) throw InputError("--grid: the spacing must be positive (cm)");
  if (options.threads < 1) throw InputError("--threads: at least 1");
  return options;
}

Garment load_garment(const std::string& name_or_file) {
  const std::filesystem::path path(name_or_file);
  if (!path.has_extension()) return make_sample_garment(name_or_file);
  PatternFile file = load_pattern_file(path);
  if (file.pattern.garments.size() != 1) {
    throw InputError(name_or_file + ": the benchmark drapes one garment, the file has " +
                     std::to_string(file.pattern.garments.size()));
  }
  return file.pattern.garments.front();
}

using Edge = std::pair<int, int>;
Edge edge(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

// The cloth's faces for Blender: pairs of triangles that make one grid cell
// (they share an edge that is a shear spring, their two other corners are
// joined by the other shear spring and the cell's four sides are
// structural springs) become one quad; the other triangles stay.
std::vector<std::vector<int>> cloth_faces(const ClothModel& model) {
  std::set<Edge> shear, structural;
  for (const Spring& s : model.springs) {
    if (s.kind == SpringKind::kShear) shear.insert(edge(s.a, s.b));
    if (s.kind == SpringKind::kStructural) structural.insert(edge(s.a, s.b));
  }
  std::map<Edge, std::vector<int>> edge_triangles;
  for (std::size_t t = 0; t < model.triangles.size(); ++t) {
    const auto& v = model.triangles[t].v;
    for (int e = 0; e < 3; ++e) {
      edge_triangles[edge(v[static_cast<std::size_t>(e)], v[static_cast<std::size_t>((e + 1) % 3)])]
          .push_back(static_cast<int>(t));
    }
  }
  const auto third = [&](int t, int a, int b) {
    for (int x : model.triangles[static_cast<std::size_t>(t)].v)
      if (x != a && x != b) return x;
    return -1;
  };
  std::vector<bool> used(model.triangles.size(), false);
  std::vector<std::vector<int>> faces;
  for (std::size_t t = 0; t < model.triangles.size(); ++t) {
    if (used[t]) continue;
    const auto& v = model.triangles[t].v;
    bool merged = false;
    for (std::size_t e = 0; e < 3 && !merged; ++e) {
      // Walking t as a → b → c, the neighbour across a–b runs b → a → d,
      // so the cell is a → d → b → c, in t's winding.
      const int a = v[e], b = v[(e + 1) % 3], c = v[(e + 2) % 3];
      if (!shear.contains(edge(a, b))) continue;
      const std::vector<int>& across = edge_triangles.at(edge(a, b));
      if (across.size() != 2) continue;
      const int u = across[0] == static_cast<int>(t) ? across[1] : across[0];
      if (used[static_cast<std::size_t>(u)]) continue;
      const int d = third(u, a, b);
      if (!shear.contains(edge(c, d)) || !structural.contains(edge(a, d)) ||
          !structural.contains(edge(d, b)) || !structural.contains(edge(b, c)) ||
          !structural.contains(edge(c, a))) {
        continue;
      }
      faces.push_back({a, d, b, c});
      used[t] = used[static_cast<std::size_t>(u)] = true;
      merged = true;
    }
    if (!merged) {
      faces.push_back({v[0], v[1], v[2]});
      used[t] = true;
    }
  }
  return faces;
}

std::string format_number(double x) {
  std::array<char, 32> buffer{};
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), x, std::chars_format::general, 9);
  return std::string(buffer.data(), result.ptr);
}

// OBJ by hand: write_obj() has no line elements, and the seams must be
// `l` lines between the particles' own vertices (docs/benchmarks.md).
std::string garment_obj(const ClothModel& model, const std::vector<std::vector<int>>& faces) {
  std::string text = "# Toile peer benchmark: placed, unsewn garment (m, y up); l = seam pair\n";
  text += "o garment\n";
  for (const Eigen::Vector3d& p : model.positions) {
    text += "v " + format_number(p.x()) + " " + format_number(p.y()) + " " + format_number(p.z()) +
            "\n";
  }
  for (const std::vector<int>& face : faces) {
    text += "f";
    for (int i : face) text += " " + std::to_string(i + 1);
    text += "\n";
  }
  for (const SeamPair& s : model.seams) {
    text += "l " + std::to_string(s.a + 1) + " " + std::to_string(s.b + 1) + "\n";
  }
  return text;
}

nlohmann::json setup_json(const Options& options, const Garment& garment, const ClothModel& model,
                          const std::vector<std::vector<int>>& faces,
                          const DrapeSettings& settings) {
  nlohmann::json constraints = nlohmann::json::array();
  for (const ConstraintTarget& c : model.constraints) {
    constraints.push_back(
        {{"particle", c.particle}, {"target", {c.position.x(), c.position.y(), c.position.z()}}});
  }
  nlohmann::json uv = nlohmann::json::array();
  for (const Eigen::Vector2d& p : model.uv_cm) uv.push_back({p.x(), p.y()});
  double rest_area_m2 = 0.0;
  for (const Triangle& t : model.triangles) rest_area_m2 += rest_area(t);
  const auto quads = std::count_if(faces.begin(), faces.end(),
                                   [](const std::vector<int>& f) { return f.size() == 4; });
  const FabricProperties& f = settings.fabric;
  const SolverSettings& s = settings.solver;
  return {
      {"format", "toile-peer-setup 1"},
      {"garment", garment.name},
      {"body", options.body.string()},
      {"grid_cm", settings.grid_cm},
      {"particles", model.particle_count()},
      {"seams", model.seams.size()},
      {"triangles", model.triangles.size()},
      {"quads", quads},
      {"rest_area_m2", rest_area_m2},
      {"uv_cm", uv},
      {"piece", model.piece},
      {"constraints", constraints},
      {"fabric",
       {{"name", f.name},
        {"areal_density_g_m2", f.areal_density},
        {"stretch_warp_N_m", f.stretch_warp},
        {"stretch_weft_N_m", f.stretch_weft},
        {"shear_N_m", f.shear},
        {"bending_N_m", f.bending},
        {"damping_s", f.damping},
        {"friction", f.friction},
        {"thickness_m", f.thickness}}},
      {"solver",
       {{"integrator", s.integrator == Integrator::kXpbd ? "xpbd" : "explicit"},
        {"time_step_s", s.time_step},
        {"substeps", s.substeps},
        {"gravity_m_s2", {s.gravity.x(), s.gravity.y(), s.gravity.z()}},
        {"drag_1_s", s.drag},
        {"seam_stiffness_N_m", s.seam_stiffness},
        {"sewing_drag_1_s", settings.sewing.drag},
        {"sewing_gap_tolerance_m", settings.sewing.gap_tolerance}}},
      {"collider",
       {{"skin_offset_m", settings.collider.skin_offset},
        {"body_friction", settings.collider.friction}}},
      {"rest",
       {{"rest_speed_m_s", settings.rest_speed},
        {"min_settle_steps", settings.min_settle_steps},
        {"max_settle_steps", settings.max_settle_steps}}},
      {"threads", options.threads},
  };
}

int run(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(options.threads));
  const Garment garment = load_garment(options.garment);
  const DrapeBody body = load_body(options.body);
  DrapeSettings settings;
  settings.grid_cm = options.grid_cm;
  settings.fabric = fabric_preset(options.fabric);

  DrapeReport placement_report;
  const BodyCollider placement_collider(body.mesh, settings.collider);
  const ClothModel model =
      prepare_cloth(garment, body, placement_collider, settings, placement_report);
  const std::vector<std::vector<int>> faces = cloth_faces(model);
  std::filesystem::create_directories(options.out_dir);
  const NamedMesh body_mesh{"body", body.mesh};
  write_obj(options.out_dir / "body.obj", std::span(&body_mesh, 1));
  write_file_atomically(options.out_dir / "garment.obj", garment_obj(model, faces));
  write_file_atomically(options.out_dir / "setup.json",
                        setup_json(options, garment, model, faces, settings).dump(1) + "\n");

  const DrapeResult result = drape(garment, body, settings);
  nlohmann::json report = drape_report_json(result.report);
  report["particles_unsewn"] = model.particle_count();
  report["threads"] = options.threads;
  write_file_atomically(options.out_dir / "toile.json", report.dump(2) + "\n");
  std::printf(
      "toile: %d particles (%d unsewn), %d steps, %.3f s, %d penetrating, seam gap %.2f mm\n",
      result.report.particles, model.particle_count(),
      result.report.sewing_steps + result.report.settle_steps, result.report.seconds_total,
      result.report.penetrating_particles, result.report.seam_gap_max_mm);
  return 0;
}

}  // namespace
}  // namespace toile

int main(int argc, char** argv) {
  try {
    return toile::run(argc, argv);
  } catch (const toile::InputError& e) {
    std::cerr << "peer_export: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "peer_export: " << e.what() << "\n";
    return 1;
  }
}
