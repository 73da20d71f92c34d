#pragma once
// Checks shared by the avatar and landmark tests: closedness and
// orientation of a mesh, a tiny OBJ reader (v and f only) for the real
// bodies, and the anatomical order of landmarks.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "toile/avatar/landmarks.hpp"
#include "toile/mesh/triangle_mesh.hpp"

namespace toile::testing {

struct Topology {
  bool closed_oriented = true;  ///< every directed edge once, its reverse once
  int euler = 0;                ///< V − E + F over used vertices
};

inline Topology topology(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c)
      ++directed[{t[static_cast<size_t>(c)], t[static_cast<size_t>((c + 1) % 3)]}];
  Topology result;
  std::map<int, int> used;
  for (const auto& t : m.triangles)
    for (int v : t) used[v] = 1;
  int edges = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1)
      result.closed_oriented = false;
    if (edge.first < edge.second || reverse == directed.end()) ++edges;
  }
  result.euler = static_cast<int>(used.size()) - edges + m.triangle_count();
  return result;
}

/// m³; positive for outward (counter-clockwise seen from outside) triangles.
inline double signed_volume(const TriangleMesh& m) {
  double six_v = 0;
  for (const auto& t : m.triangles)
    six_v += m.positions[static_cast<size_t>(t[0])].dot(
        m.positions[static_cast<size_t>(t[1])].cross(m.positions[static_cast<size_t>(t[2])]));
  return six_v / 6;
}

/// Positions scaled by `scale`; polygons fanned into triangles.
inline TriangleMesh read_obj(const std::string& path, double scale) {
  TriangleMesh m;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      double x = 0, y = 0, z = 0;
      s >> x >> y >> z;
      m.positions.emplace_back(scale * x, scale * y, scale * z);
    } else if (tag == "f") {
      std::vector<int> corners;
      std::string word;
      while (s >> word) corners.push_back(std::stoi(word.substr(0, word.find('/'))) - 1);
      for (size_t i = 1; i + 1 < corners.size(); ++i)
        m.triangles.push_back({corners[0], corners[i], corners[i + 1]});
    }
  }
  return m;
}

/// ankle < knee < crotch < hips < waist < bust < armpit ≤ shoulder < neck in
/// y, wrist ≤ elbow < shoulder; left at +x, right at −x; front ahead of back.
inline void expect_anatomical_order(const Landmarks& l) {
  auto y = [&](const std::string& name) { return l.at(name).y(); };
  for (const std::string side : {"_left", "_right"}) {
    EXPECT_LT(y("ankle" + side), y("knee" + side));
    EXPECT_LT(y("knee" + side), y("crotch"));
    EXPECT_LT(y("armpit" + side), y("shoulder" + side) + 1e-9);
    EXPECT_LT(y("shoulder" + side), y("neck"));
    EXPECT_GT(y("armpit" + side), y("bust"));
    EXPECT_LT(y("wrist" + side), y("elbow" + side) + 0.01);  // hanging, or level in a T-pose
    EXPECT_LT(y("elbow" + side), y("shoulder" + side));
  }
  EXPECT_LT(y("crotch"), y("hips"));
  EXPECT_LT(y("hips"), y("waist"));
  EXPECT_LT(y("waist"), y("underbust"));
  EXPECT_LT(y("underbust"), y("bust"));
  const double centre = l.at("waist").x();
  for (const std::string part : {"shoulder", "armpit", "elbow", "wrist", "knee", "ankle"}) {
    EXPECT_GT(l.at(part + "_left").x(), centre) << part;
    EXPECT_LT(l.at(part + "_right").x(), centre) << part;
  }
  for (const std::string part : {"bust", "waist", "hips"}) {
    EXPECT_GT(l.at(part + "_left").x(), l.at(part).x()) << part;
    EXPECT_LT(l.at(part + "_right").x(), l.at(part).x()) << part;
    EXPECT_GT(l.at(part + "_front").z(), l.at(part + "_back").z()) << part;
  }
  EXPECT_GT(l.at("neck_front").z(), l.at("neck_back").z());
  // Left and right mirror each other on a symmetric body (within 1.5 cm).
  for (const std::string part : {"shoulder", "armpit", "wrist", "knee", "ankle"}) {
    EXPECT_NEAR(l.at(part + "_left").x() - centre, centre - l.at(part + "_right").x(), 0.015)
        << part;
    EXPECT_NEAR(l.at(part + "_left").y(), l.at(part + "_right").y(), 0.015) << part;
  }
}

}  // namespace toile::testing
