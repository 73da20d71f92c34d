#include "toile/drape/layers.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "toile/error.hpp"
#include "toile/mesh/self_intersection.hpp"

namespace toile {
namespace {

// Per triangle, whether to reverse it so that it winds as its neighbours
// do: a walk over the edges shared by exactly two triangles, from the
// lowest-numbered triangle of each connected part. `part` gets each
// triangle's part.
std::vector<char> consistent_winding(const TriangleMesh& mesh, std::vector<int>& part) {
  const std::size_t n = mesh.triangles.size();
  const std::vector<std::pair<std::int64_t, int>> edges = sorted_edges(mesh);
  // Each triangle's neighbours over a two-triangle edge, with whether the
  // two run the edge the same way (then one must be reversed).
  std::vector<std::vector<std::pair<int, bool>>> across(n);
  const auto forward = [&](int slot) {  // the edge's first vertex, as the triangle runs it
    return mesh.triangles[static_cast<std::size_t>(slot / 3)][static_cast<std::size_t>(slot % 3)];
  };
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    if (edges[i].first != edges[i + 1].first) continue;
    if (i + 2 < edges.size() && edges[i + 2].first == edges[i].first) continue;
    if (i > 0 && edges[i - 1].first == edges[i].first) continue;
    const int a = edges[i].second, b = edges[i + 1].second;
    const bool same_way = forward(a) == forward(b);
    across[static_cast<std::size_t>(a / 3)].emplace_back(b / 3, same_way);
    across[static_cast<std::size_t>(b / 3)].emplace_back(a / 3, same_way);
  }
  std::vector<char> reverse(n, 0);
  part.assign(n, -1);
  int parts = 0;
  std::vector<int> stack;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (part[seed] >= 0) continue;
    part[seed] = parts;
    stack.push_back(static_cast<int>(seed));
    while (!stack.empty()) {
      const auto t = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      for (const auto& [u, same_way] : across[t]) {
        const auto ui = static_cast<std::size_t>(u);
        if (part[ui] >= 0) continue;
        part[ui] = parts;
        reverse[ui] = static_cast<char>(reverse[t] != static_cast<char>(same_way));
        stack.push_back(u);
      }
    }
    ++parts;
  }
  return reverse;
}

// A layer's thickest fabric (m).
double layer_thickness(const LayerBeneath& layer) {
  return fabrics_by_piece(*layer.garment, *layer.settings).thickest();
}

// m between two layers' surfaces beyond their half thicknesses: cloths in
// contact press their fibres together, but a render needs them apart.
constexpr double kLayerGap = 0.001;

// The cloths of `parts` as one: particles, springs, triangles, pieces,
// constraints and seams renumbered after the parts before them.
// `first_particle` gets where each part starts, with the total last.
ClothModel joined_cloths(std::span<const ClothModel* const> parts,
                         std::vector<int>& first_particle) {
  ClothModel all;
  first_particle.clear();
  int pieces = 0;
  for (const ClothModel* part : parts) {
    const int first = all.particle_count();
    first_particle.push_back(first);
    all.positions.insert(all.positions.end(), part->positions.begin(), part->positions.end());
    all.uv_cm.insert(all.uv_cm.end(), part->uv_cm.begin(), part->uv_cm.end());
    int part_pieces = 0;
    for (const int piece : part->piece) {
      all.piece.push_back(piece + pieces);
      part_pieces = std::max(part_pieces, piece + 1);
    }
    for (Spring s : part->springs) {
      s.a += first, s.b += first;
      all.springs.push_back(s);
    }
    for (Triangle t : part->triangles) {
      for (int& v : t.v) v += first;
      t.piece += pieces;
      part_pieces = std::max(part_pieces, t.piece - pieces + 1);
      all.triangles.push_back(t);
    }
    for (const int f : part->fixed) all.fixed.push_back(f + first);
    for (ConstraintTarget c : part->constraints) {
      c.particle += first;
      all.constraints.push_back(c);
    }
    for (SeamPair pair : part->seams) {
      pair.a += first, pair.b += first;
      all.seams.push_back(pair);
    }
    for (SeamSlider slider : part->sliders) {
      slider.particle += first, slider.a += first, slider.b += first;
      all.sliders.push_back(slider);
    }
    pieces += part_pieces;
  }
  first_particle.push_back(all.particle_count());
  return all;
}

}  // namespace

std::vector<TriangleMesh> layer_surfaces(std::span<const LayerBeneath> beneath,
                                         const BodyCollider& body) {
  std::vector<TriangleMesh> surfaces;
  for (const LayerBeneath& layer : beneath) {
    surfaces.push_back(outward_layer_surface(layer.result->cloth, body));
  }
  return surfaces;
}

// The layers beneath as one obstacle while the next layer is sewn: their
// surfaces together, kept at half the thickest one's thickness and the
// layer gap, with the grippiest one's friction. Its inside search reaches
// 10 cm: pieces arranged round the body may start that far under a loose
// layer, and go out through it on the first substep.
std::unique_ptr<BodyCollider> layers_collider(std::span<const LayerBeneath> beneath,
                                              std::span<const TriangleMesh> surfaces,
                                              const BodyColliderSettings& body_settings) {
  if (beneath.empty()) return nullptr;
  constexpr double kLayerInsideSearch = 0.10;  // m
  TriangleMesh all;
  BodyColliderSettings settings;
  settings.use_octree = body_settings.use_octree;
  settings.friction = 0.0;
  settings.skin_offset = 0.0;
  settings.inside_search = kLayerInsideSearch;
  for (std::size_t i = 0; i < beneath.size(); ++i) {
    append_mesh(all, surfaces[i]);
    settings.friction = std::max(settings.friction, beneath[i].settings->fabric.friction);
    settings.skin_offset =
        std::max(settings.skin_offset, 0.5 * layer_thickness(beneath[i]) + kLayerGap);
  }
  return std::make_unique<BodyCollider>(all, settings);
}

// How far the layers beneath stand off the body (cm): the 90th percentile
// of their particles' distances to it, up to 10 cm. The next layer's
// arranged pieces start that much further out.
double layers_standoff_cm(std::span<const LayerBeneath> beneath, const BodyCollider& body) {
  constexpr double kReach = 0.10;  // m
  std::vector<double> distances;
  for (const LayerBeneath& layer : beneath) {
    for (const Eigen::Vector3d& p : layer.result->cloth.positions) {
      distances.push_back(std::max(0.0, body.signed_distance(p, kReach)));
    }
  }
  if (distances.empty()) return 0.0;
  const auto p90 = distances.begin() + static_cast<std::ptrdiff_t>(0.9 * (distances.size() - 1));
  std::nth_element(distances.begin(), p90, distances.end());
  return 100.0 * *p90;
}

// The crossings of `cloth` with the layers beneath (their surfaces facing
// out) and its particles under them (signed distance below zero, within
// 5 cm, against the open surfaces).
void measure_layer_contact(const ClothModel& cloth, std::span<const TriangleMesh> surfaces,
                           DrapeReport& report) {
  report.crossings_with_layers_below = 0;
  report.particles_under_layers_below = 0;
  if (surfaces.empty()) return;
  report.crossings_with_layers_below = crossings_between(cloth_surface(cloth), surfaces);
  TriangleMesh all;
  for (const TriangleMesh& surface : surfaces) append_mesh(all, surface);
  const BodyCollider layers(all);
  constexpr double kSearch = 0.05;  // m
  for (const Eigen::Vector3d& p : cloth.positions) {
    if (layers.signed_distance(p, kSearch) < 0.0) ++report.particles_under_layers_below;
  }
}

FabricsByPiece joined_fabrics(std::span<const LayerBeneath> beneath, const Garment& garment,
                              const FabricsByPiece& fabrics) {
  if (beneath.empty()) return fabrics;
  std::vector<FabricProperties> all;
  const auto add = [&](const Garment& g, const FabricsByPiece& f) {
    for (std::size_t k = 0; k < g.pieces.size(); ++k)
      all.push_back(f.of_piece(static_cast<int>(k)));
  };
  for (const LayerBeneath& layer : beneath) {
    add(*layer.garment, fabrics_by_piece(*layer.garment, *layer.settings));
  }
  add(garment, fabrics);
  return FabricsByPiece(std::move(all));
}

WornCloths::WornCloths(std::span<const LayerBeneath> beneath, const ClothModel& garment) {
  std::vector<const ClothModel*> parts;
  for (const LayerBeneath& layer : beneath) parts.push_back(&layer.result->cloth);
  parts.push_back(&garment);
  cloth_ = joined_cloths(parts, first_);
}

SelfCollisionLayers WornCloths::layers(const BodyCollider& body, bool within_layers) const {
  SelfCollisionLayers layers;
  layers.within_layers = within_layers;
  layers.particle_layer.resize(static_cast<std::size_t>(cloth_.particle_count()));
  for (std::size_t part = 0; part + 1 < first_.size(); ++part) {
    std::fill(layers.particle_layer.begin() + first_[part],
              layers.particle_layer.begin() + first_[part + 1], static_cast<int>(part));
  }
  layers.outward = outward_winding(cloth_, body);
  return layers;
}

void WornCloths::split(std::span<const LayerBeneath> beneath, ClothModel& garment) const {
  const auto positions_of = [&](std::size_t part) {
    return std::vector<Eigen::Vector3d>(cloth_.positions.begin() + first_[part],
                                        cloth_.positions.begin() + first_[part + 1]);
  };
  for (std::size_t i = 0; i < beneath.size(); ++i) {
    beneath[i].result->cloth.positions = positions_of(i);
  }
  garment.positions = positions_of(beneath.size());
}

double layered_thickness(std::span<const LayerBeneath> beneath, const FabricsByPiece& fabrics,
                         double thickness) {
  if (beneath.empty()) return thickness;
  double thickest = fabrics.thickest();
  for (const LayerBeneath& layer : beneath) thickest = std::max(thickest, layer_thickness(layer));
  return std::max(thickness, thickest + kLayerGap);
}

int crossings_between(const TriangleMesh& outer, std::span<const TriangleMesh> beneath) {
  TriangleMesh all = outer;
  all.normals.clear();
  all.uvs.clear();
  int within = static_cast<int>(self_intersecting_pairs(outer).size());
  for (const TriangleMesh& mesh : beneath) {
    append_mesh(all, mesh);
    within += static_cast<int>(self_intersecting_pairs(mesh).size());
  }
  return static_cast<int>(self_intersecting_pairs(all).size()) - within;
}

std::vector<signed char> outward_winding(const ClothModel& cloth, const BodyCollider& body) {
  const TriangleMesh surface = cloth_surface(cloth);
  std::vector<int> part;
  const std::vector<char> reverse = consistent_winding(surface, part);
  // Each part's vote: a triangle's area, weighted by how near the body it
  // is (within kReach), for when its consistent normal points away from the
  // body (the signed distance grows along it), against when it points at it.
  constexpr double kReach = 0.10, kProbe = 0.002;  // m
  const int parts = part.empty() ? 0 : *std::max_element(part.begin(), part.end()) + 1;
  std::vector<double> vote(static_cast<std::size_t>(parts), 0.0);
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& tri = surface.triangles[t];
    const Eigen::Vector3d& a = surface.positions[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = surface.positions[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = surface.positions[static_cast<std::size_t>(tri[2])];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double area2 = cross.norm();
    if (!(area2 > 0.0)) continue;
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    const Eigen::Vector3d n = (reverse[t] ? -1.0 : 1.0) * cross / area2;
    const double d = body.signed_distance(centroid, kReach);
    if (d >= kReach) continue;
    const double along = body.signed_distance(centroid + kProbe * n, kReach + kProbe) -
                         body.signed_distance(centroid - kProbe * n, kReach + kProbe);
    vote[static_cast<std::size_t>(part[t])] += (along > 0.0 ? 1.0 : -1.0) * area2 * (kReach - d);
  }
  std::vector<signed char> outward(surface.triangles.size());
  for (std::size_t t = 0; t < outward.size(); ++t) {
    const bool turned = (reverse[t] != 0) != (vote[static_cast<std::size_t>(part[t])] < 0.0);
    outward[t] = static_cast<signed char>(turned ? -1 : 1);
  }
  return outward;
}

TriangleMesh outward_layer_surface(const ClothModel& draped, const BodyCollider& body) {
  TriangleMesh surface = cloth_surface(draped);
  const std::vector<signed char> outward = outward_winding(draped, body);
  for (std::size_t t = 0; t < outward.size(); ++t) {
    if (outward[t] < 0) std::swap(surface.triangles[t][1], surface.triangles[t][2]);
  }
  return surface;
}

std::vector<DrapeResult> drape_layers(std::span<const GarmentLayer> layers, const DrapeBody& body) {
  std::vector<DrapeResult> results;
  results.reserve(layers.size());  // the layers beneath point into it
  std::vector<DrapeSettings> settings;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    settings.push_back(layers[i].settings);
    if (i + 1 < layers.size()) settings.back().stop_after = DrapeStage::kDraped;
  }
  std::vector<LayerBeneath> beneath;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    try {
      results.push_back(drape(layers[i].garment, body, settings[i], beneath));
    } catch (const InputError& e) {
      throw InputError("layer " + std::to_string(i + 1) + " (" + layers[i].garment.name +
                       "): " + e.what());
    }
    if (results.back().report.cancelled) break;
    beneath.push_back({&layers[i].garment, &settings[i], &results.back()});
  }
  return results;
}

}  // namespace toile
