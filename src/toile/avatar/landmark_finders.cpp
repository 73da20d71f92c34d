#include "toile/avatar/landmark_finders.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "toile/avatar/convex_hull.hpp"

namespace toile {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string side_name(int side) {
  return side > 0 ? "left" : "right";
}
std::string suffix(int side) {
  return side > 0 ? "_left" : "_right";
}

// Bisection on a predicate false at lo and true at hi.
template <class Predicate>
double bisect(double lo, double hi, Predicate&& predicate, int iterations = 12) {
  for (int i = 0; i < iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    (predicate(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// The torso at level k, or LandmarkNotFound for `names`.
const Contour& torso_or_fail(BodyScan& scan, int k, const std::vector<std::string>& names) {
  const std::optional<Contour>& t = scan.torso_at_level(k);
  if (!t) {
    throw LandmarkNotFound(
        names, "the torso section at y = " + std::to_string(scan.level_y(k)) + " is missing");
  }
  return *t;
}

double front_of(const Contour& c) {
  double front = -std::numeric_limits<double>::max();
  for (const Vector2d& p : c.points) front = std::max(front, p.y());
  return front;
}

double back_of(const Contour& c) {
  double back = std::numeric_limits<double>::max();
  for (const Vector2d& p : c.points) back = std::min(back, p.y());
  return back;
}

// The highest point of the body's surface straight below (x, ·, z) that
// lies lower than `below_y`: where a vertical line first meets the body
// from above. Nothing there: none.
std::optional<Vector3d> surface_top(const TriangleMesh& mesh, double x, double z, double below_y) {
  std::optional<Vector3d> best;
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.positions[static_cast<std::size_t>(t[0])];
    const Vector3d& b = mesh.positions[static_cast<std::size_t>(t[1])];
    const Vector3d& c = mesh.positions[static_cast<std::size_t>(t[2])];
    const double det = (b.x() - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (b.z() - a.z());
    if (std::abs(det) < 1e-14) continue;
    const double u = ((x - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (z - a.z())) / det;
    const double v = ((b.x() - a.x()) * (z - a.z()) - (x - a.x()) * (b.z() - a.z())) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const double y = a.y() + u * (b.y() - a.y()) + v * (c.y() - a.y());
    if (y < below_y && (!best || y > best->y())) best = Vector3d(x, y, z);
  }
  return best;
}

// For each vertex, the vertices sharing an edge with it.
std::vector<std::vector<int>> vertex_neighbours(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> neighbours(mesh.positions.size());
  for (const auto& t : mesh.triangles)
    for (std::size_t c = 0; c < 3; ++c) {
      neighbours[static_cast<std::size_t>(t[c])].push_back(t[(c + 1) % 3]);
      neighbours[static_cast<std::size_t>(t[(c + 1) % 3])].push_back(t[c]);
    }
  return neighbours;
}

// The vertices satisfying `keep` connected through such vertices (along
// mesh edges) to the one of them nearest `seed`; none if none does.
template <class Keep>
std::vector<int> connected_part(const TriangleMesh& mesh,
                                const std::vector<std::vector<int>>& neighbours,
                                const Vector3d& seed, Keep&& keep) {
  int start = -1;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (keep(static_cast<int>(i)) &&
        (start < 0 || (mesh.positions[i] - seed).squaredNorm() <
                          (mesh.positions[static_cast<std::size_t>(start)] - seed).squaredNorm()))
      start = static_cast<int>(i);
  if (start < 0) return {};
  std::vector<char> reached(mesh.positions.size(), 0);
  std::vector<int> part{start};
  reached[static_cast<std::size_t>(start)] = 1;
  for (std::size_t next = 0; next < part.size(); ++next)
    for (int n : neighbours[static_cast<std::size_t>(part[next])])
      if (!reached[static_cast<std::size_t>(n)] && keep(n)) {
        reached[static_cast<std::size_t>(n)] = 1;
        part.push_back(n);
      }
  return part;
}

// The lower and higher of the two armpits' first levels above the join.
std::pair<int, int> armpit_levels(const BodyScan& scan, const Landmarks& l) {
  const int left = scan.level_above(l.at("armpit_left").y());
  const int right = scan.level_above(l.at("armpit_right").y());
  return {std::min(left, right), std::max(left, right)};
}

// A raised arm's shoulder point: the top of the body straight above the
// armpit, where the arm begins. (The top outline of a smooth shoulder has no
// turn there to find: on the SMPL template it falls from the neck and runs
// out along the arm in one gentle curve.)
Vector3d t_pose_shoulder(BodyScan& scan, int side, const Vector3d& armpit, const Vector3d& neck) {
  const auto top = surface_top(scan.mesh(), armpit.x(), armpit.z(), neck.y());
  if (!top) {
    throw LandmarkNotFound({"shoulder" + suffix(side)}, "nothing above the armpit below the neck");
  }
  return *top;
}

}  // namespace

LandmarkNotFound::LandmarkNotFound(std::vector<std::string> names, const std::string& why)
    : InputError("no " + join(names) + ": " + why), names_(std::move(names)) {}

void add_section(Landmarks& l, const std::string& name, const Contour& c, double y) {
  const Vector3d origin(0, y, 0);
  const Vector3d u = Vector3d::UnitX(), v = Vector3d::UnitZ();
  l.points[name] = c.centroid3;
  l.points[name + "_front"] = contour_point_towards(c, c.centroid, Vector2d(0, 1), origin, u, v);
  l.points[name + "_back"] = contour_point_towards(c, c.centroid, Vector2d(0, -1), origin, u, v);
  l.points[name + "_left"] = contour_point_towards(c, c.centroid, Vector2d(1, 0), origin, u, v);
  l.points[name + "_right"] = contour_point_towards(c, c.centroid, Vector2d(-1, 0), origin, u, v);
  l.girths_cm[name] = 100 * c.girth();
}

void find_crotch(BodyScan& scan, Landmarks& l) {
  const auto level = [&](double f) { return scan.level_at_fraction(f); };
  int crotch_k = -1;
  for (int k = level(0.30); k <= level(0.65) && crotch_k < 0; ++k) {
    bool joined = true;
    for (int j = k; j <= k + level(0.03) && joined; ++j)
      joined = scan.torso_at_level(j).has_value();
    if (joined) crotch_k = k;
  }
  if (crotch_k <= level(0.30)) {
    throw LandmarkNotFound({"crotch"},
                           "no two legs joining at a crotch between 30% and 65% of the height");
  }
  for (const int side : {1, -1}) {
    if (!scan.leg(scan.level_y(crotch_k - 2), side)) {
      throw LandmarkNotFound({"crotch"}, "no " + side_name(side) + " leg below the crotch");
    }
  }
  const double crotch_y = bisect(scan.level_y(crotch_k - 1), scan.level_y(crotch_k),
                                 [&](double y) { return scan.torso(y).has_value(); });
  // The first joined sections can be lopsided: the axis a little higher.
  const Contour& above = torso_or_fail(scan, crotch_k + level(0.01), {"crotch"});
  l.points["crotch"] = Vector3d(above.centroid3.x(), crotch_y, above.centroid3.z());
}

std::array<ArmStart, 2> find_armpits(BodyScan& scan, Landmarks& l) {
  const std::vector<std::string> names = {"armpit_left", "armpit_right"};
  const int crotch_k = scan.level_above(l.at("crotch").y());
  constexpr double kJump = 0.02;  // m per level; a torso's side never moves this fast
  std::array<ArmStart, 2> starts;
  for (const int side : {1, -1}) {
    int found = -1;
    for (int k = crotch_k + scan.level_at_fraction(0.08); k <= scan.level_at_fraction(0.95); ++k) {
      if (scan.reach(torso_or_fail(scan, k, names), side) -
              scan.reach(torso_or_fail(scan, k - 1, names), side) >
          kJump) {
        found = k;
        break;
      }
    }
    if (found < 0) {
      throw LandmarkNotFound({"armpit" + suffix(side)},
                             "the torso's side never jumps out where an arm joins it (arms must "
                             "be apart from the torso)");
    }
    Vector2d below_point = Vector2d::Zero();
    const double below = scan.reach(torso_or_fail(scan, found - 1, names), side, &below_point);
    const double y = bisect(scan.level_y(found - 1), scan.level_y(found), [&](double yy) {
      const auto t = scan.torso(yy);
      return t && scan.reach(*t, side) > below + 0.5 * kJump;
    });
    // The junction's lowest point: halfway across the gap between the torso
    // and the arm's contour just below, whose outermost point starts the arm.
    Vector2d point = below_point;
    double best_gap = std::numeric_limits<double>::max();
    ArmStart& start = starts[side > 0 ? 0 : 1];
    for (const Contour& c : scan.at(scan.level_y(found - 1))) {
      if (side * (c.centroid.x() - scan.centre_x()) <= below) continue;
      bool nearest = false;
      for (const Vector2d& p : c.points) {
        const double gap = (p - below_point).norm();
        if (gap < best_gap) best_gap = gap, point = 0.5 * (p + below_point), nearest = true;
      }
      if (!nearest) continue;
      start.centroid = c.centroid3;
      Vector2d outside = c.points.front();
      for (const Vector2d& p : c.points)
        if (side * p.x() > side * outside.x()) outside = p;
      start.outside = Vector3d(outside.x(), scan.level_y(found - 1), outside.y());
    }
    l.points["armpit" + suffix(side)] = Vector3d(point.x(), y, point.y());
  }
  return starts;
}

void find_neck(BodyScan& scan, Landmarks& l) {
  const int high = armpit_levels(scan, l).second;
  int neck_k = -1;
  double thinnest = std::numeric_limits<double>::max();
  for (int k = high + scan.level_at_fraction(0.02); k <= scan.level_at_fraction(0.91); ++k) {
    const double g = torso_or_fail(scan, k, {"neck"}).girth();
    if (g < thinnest) thinnest = g, neck_k = k;
  }
  if (neck_k < 0) throw LandmarkNotFound({"neck"}, "no section above the armpits");
  add_section(l, "neck", torso_or_fail(scan, neck_k, {"neck"}), scan.level_y(neck_k));
  for (const char* drop : {"neck_left", "neck_right"}) l.points.erase(drop);
}

void find_shoulders(BodyScan& scan, Landmarks& l) {
  const double H = scan.height();
  const int neck_k = scan.level_of(l.at("neck").y());
  for (const int side : {1, -1}) {
    const std::vector<std::string> names = {"shoulder" + suffix(side)};
    const Vector3d& armpit = l.at("armpit" + suffix(side));
    const int first = scan.level_above(armpit.y());
    std::vector<Vector2d> outline;  // (reach, y)
    for (int k = first; k <= neck_k; ++k)
      outline.emplace_back(scan.reach(torso_or_fail(scan, k, names), side), scan.level_y(k));
    if (outline.size() < 3) throw LandmarkNotFound(names, "the neck is not above the armpit");
    const double reach_neck = outline.back().x(), reach_arm = outline.front().x();
    double widest = reach_arm;
    for (const Vector2d& o : outline) widest = std::max(widest, o.x());
    if (widest - side * (armpit.x() - scan.centre_x()) > 0.15 * H) {
      // Arms raised toward a T-pose: above the armpit the front outline runs
      // out along the arm, and the shoulder point is above the armpit.
      l.points["shoulder" + suffix(side)] = t_pose_shoulder(scan, side, armpit, l.at("neck"));
      continue;
    }
    int corner = -1;
    const double eligible = reach_neck + 0.3 * (reach_arm - reach_neck);
    const int w = std::max(2, static_cast<int>(std::lround(0.012 * BodyScan::kLevels)));
    double sharpest = 0;
    for (int i = w; i + w < static_cast<int>(outline.size()); ++i) {
      if (outline[static_cast<std::size_t>(i)].x() < eligible) continue;
      const Vector2d a =
          (outline[static_cast<std::size_t>(i)] - outline[static_cast<std::size_t>(i - w)])
              .normalized();
      const Vector2d b =
          (outline[static_cast<std::size_t>(i + w)] - outline[static_cast<std::size_t>(i)])
              .normalized();
      const double turn = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
      if (turn > sharpest) sharpest = turn, corner = i;
    }
    if (corner < 0) throw LandmarkNotFound(names, "no corner between the arm and the neck");
    const int k = first + corner;
    Vector2d where = Vector2d::Zero();
    scan.reach(torso_or_fail(scan, k, names), side, &where);
    l.points["shoulder" + suffix(side)] = Vector3d(where.x(), scan.level_y(k), where.y());
  }
}

void find_shoulder_line(BodyScan& scan, Landmarks& l) {
  const Vector3d& left = l.at("shoulder_left");
  const Vector3d& right = l.at("shoulder_right");
  const auto section = scan.torso(std::min(left.y(), right.y()));
  if (!section) throw LandmarkNotFound({"across_back"}, "no torso section at the shoulders");
  // The two arcs between the shoulder points; the back's lies farther back (−z).
  const std::vector<Vector2d>& pts = section->points;
  const auto nearest = [&](const Vector3d& p) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if ((pts[i] - Vector2d(p.x(), p.z())).squaredNorm() <
          (pts[best] - Vector2d(p.x(), p.z())).squaredNorm())
        best = i;
    return best;
  };
  const std::size_t a = nearest(left), b = nearest(right);
  double length[2] = {0, 0}, depth[2] = {0, 0};
  int count[2] = {0, 0};
  for (std::size_t i = a; i != b; i = (i + 1) % pts.size()) {
    length[0] += (pts[(i + 1) % pts.size()] - pts[i]).norm();
    depth[0] += pts[i].y(), ++count[0];
  }
  for (std::size_t i = b; i != a; i = (i + 1) % pts.size()) {
    length[1] += (pts[(i + 1) % pts.size()] - pts[i]).norm();
    depth[1] += pts[i].y(), ++count[1];
  }
  const bool first_is_back =
      count[0] > 0 && (count[1] == 0 || depth[0] / count[0] < depth[1] / count[1]);
  l.girths_cm["across_back"] = 100 * length[first_is_back ? 0 : 1];

  // The shoulder line's inner end just beside the neck (the high point
  // shoulder, where a bodice's shoulder seam meets its neckline) and its
  // middle, halfway to the shoulder point, where a strap rests.
  const Vector3d& neck = l.at("neck");
  const int neck_k = scan.level_of(neck.y());
  const Contour& neck_section = torso_or_fail(scan, neck_k, {"neck_shoulder_left"});
  for (const int side : {1, -1}) {
    const Vector3d& shoulder = l.at("shoulder" + suffix(side));
    const double neck_side =
        scan.centre_x() + side * (scan.reach(neck_section, side) + 0.005 * scan.height());
    auto top_at = [&](double x, const std::string& name) {
      const double z =
          neck.z() + (x - neck_side) / (shoulder.x() - neck_side) * (shoulder.z() - neck.z());
      const auto top = surface_top(scan.mesh(), x, z, neck.y());
      if (!top) throw LandmarkNotFound({name}, "nothing under the shoulder line there");
      return *top;
    };
    l.points["neck_shoulder" + suffix(side)] = top_at(neck_side, "neck_shoulder" + suffix(side));
    l.points["mid_shoulder" + suffix(side)] =
        top_at(0.5 * (neck_side + shoulder.x()), "mid_shoulder" + suffix(side));
  }
}

void find_bust(BodyScan& scan, Landmarks& l) {
  const double crotch_y = l.at("crotch").y();
  const int low_k = armpit_levels(scan, l).first;
  const double armpit_low_y = std::min(l.at("armpit_left").y(), l.at("armpit_right").y());
  const int band_low = scan.level_of(armpit_low_y - 0.35 * (armpit_low_y - crotch_y));
  const int band_high = low_k - scan.level_at_fraction(0.01);
  if (band_high <= band_low)
    throw LandmarkNotFound({"bust"}, "no chest between crotch and armpits");
  std::vector<double> fronts;
  for (int k = band_low; k <= band_high; ++k)
    fronts.push_back(front_of(torso_or_fail(scan, k, {"bust"})));
  // Going down from the armpits, the first peak of the front standing out
  // over ±1.2% of the height by 2 mm: a ribcage or belly lower down can be
  // more forward than a small bust.
  const int w = std::max(2, scan.level_at_fraction(0.012));
  int bust_k = -1;
  for (int i = static_cast<int>(fronts.size()) - 1 - w; i >= w && bust_k < 0; --i) {
    const std::size_t c = static_cast<std::size_t>(i);
    bool peak = fronts[c] > fronts[c + static_cast<std::size_t>(w)] + 0.002 &&
                fronts[c] > fronts[c - static_cast<std::size_t>(w)] + 0.002;
    for (int j = i - w; j <= i + w && peak; ++j)
      peak = fronts[static_cast<std::size_t>(j)] <= fronts[c];
    if (peak) bust_k = band_low + i;
  }
  if (bust_k < 0) {
    bust_k = band_low +
             static_cast<int>(std::max_element(fronts.begin(), fronts.end()) - fronts.begin());
  }
  add_section(l, "bust", torso_or_fail(scan, bust_k, {"bust"}), scan.level_y(bust_k));
  // The chest: the fullest section from the bust up to the armpits, a tape
  // under the arms. A bodice must pass round it as well as the bust.
  double chest = 0;
  for (int k = bust_k; k < low_k; ++k)
    chest = std::max(chest, torso_or_fail(scan, k, {"bust"}).girth());
  l.girths_cm["chest"] = 100 * chest;
}

void find_waist(BodyScan& scan, Landmarks& l) {
  const double crotch_y = l.at("crotch").y(), bust_y = l.at("bust").y();
  const double span = bust_y - crotch_y;
  int waist_k = -1;
  double thinnest = std::numeric_limits<double>::max();
  for (int k = scan.level_of(crotch_y + 0.35 * span); k <= scan.level_of(bust_y - 0.15 * span);
       ++k) {
    const double g = torso_or_fail(scan, k, {"waist"}).girth();
    if (g < thinnest) thinnest = g, waist_k = k;
  }
  if (waist_k < 0) throw LandmarkNotFound({"waist"}, "no section between the crotch and the bust");
  add_section(l, "waist", torso_or_fail(scan, waist_k, {"waist"}), scan.level_y(waist_k));
}

void find_underbust(BodyScan& scan, Landmarks& l) {
  const int waist_k = scan.level_of(l.at("waist").y());
  const int bust_k = scan.level_of(l.at("bust").y());
  if (bust_k <= waist_k) throw LandmarkNotFound({"underbust"}, "the bust is not above the waist");
  std::vector<double> front;
  for (int k = waist_k; k <= bust_k; ++k)
    front.push_back(front_of(torso_or_fail(scan, k, {"underbust"})));
  const double base = *std::min_element(front.begin(), front.end());
  const double bust_front = front.back();
  int underbust_k = bust_k - static_cast<int>(std::lround(0.27 * (bust_k - waist_k)));
  if (bust_front - base > 0.01) {
    for (int k = bust_k; k >= waist_k; --k)
      if (front[static_cast<std::size_t>(k - waist_k)] <= base + 0.3 * (bust_front - base)) {
        underbust_k = k;
        break;
      }
  }
  add_section(l, "underbust", torso_or_fail(scan, underbust_k, {"underbust"}),
              scan.level_y(underbust_k));
}

void find_hips(BodyScan& scan, Landmarks& l) {
  const int crotch_k = scan.level_above(l.at("crotch").y());
  const int waist_k = scan.level_of(l.at("waist").y());
  // With the legs apart the widest section is at the crotch, spanning the
  // thighs: no hip girth. The seat reaches farthest back.
  int hips_k = -1;
  double farthest = std::numeric_limits<double>::max();
  for (int k = crotch_k + scan.level_at_fraction(0.01); k <= waist_k - scan.level_at_fraction(0.03);
       ++k) {
    const double back = back_of(torso_or_fail(scan, k, {"hips"}));
    if (back < farthest) farthest = back, hips_k = k;
  }
  if (hips_k < 0) throw LandmarkNotFound({"hips"}, "no section between the crotch and the waist");
  add_section(l, "hips", torso_or_fail(scan, hips_k, {"hips"}), scan.level_y(hips_k));
}

void find_knees_and_ankles(BodyScan& scan, Landmarks& l) {
  const auto level = [&](double f) { return scan.level_at_fraction(f); };
  for (const int side : {1, -1}) {
    auto thinnest = [&](double from, double to, double typical, const std::string& name) {
      double best = std::numeric_limits<double>::max();
      int best_k = -1;
      for (int k = level(from); k <= level(to); ++k) {
        const auto leg = scan.leg(scan.level_y(k), side);
        if (!leg) continue;
        const double g = leg->girth();
        if (g < best) best = g, best_k = k, l.points[name + suffix(side)] = leg->centroid3;
      }
      if (best_k < 0) throw LandmarkNotFound({name + suffix(side)}, "no leg section there");
      if (best_k == level(from) || best_k == level(to)) {
        const auto leg = scan.leg(scan.level_y(level(typical)), side);
        if (!leg) throw LandmarkNotFound({name + suffix(side)}, "no leg section there");
        l.points[name + suffix(side)] = leg->centroid3;
      }
    };
    thinnest(0.25, 0.32, 0.285, "knee");
    thinnest(0.035, 0.12, 0.07, "ankle");
  }
}

namespace {

struct ArmSection {
  Vector3d centre;
  double girth = 0;  // m, convex hull perimeter
  double arc = 0;    // m along the centre line from the joint
};

// The arm's section across `direction` at `at`: the arm's contours near the
// line together (where the hand splits into fingers), none when the plane
// cuts only the torso or the arm where it joins the torso.
std::optional<ArmSection> arm_section(BodyScan& scan, const Vector3d& at,
                                      const Vector3d& direction) {
  Vector3d u, v;
  std::vector<Vector2d> points;
  Vector2d weighted = Vector2d::Zero();
  double area = 0;
  for (Contour& c : scan.across(at, direction, u, v)) {
    bool small = true;
    for (const Vector2d& p : c.points) small = small && p.norm() < 0.15;
    if (!small || (!c.contains(Vector2d::Zero()) && c.centroid.norm() > 0.06)) continue;
    points.insert(points.end(), c.points.begin(), c.points.end());
    weighted += c.area * c.centroid;
    area += c.area;
  }
  if (area <= 0) return std::nullopt;
  const Vector2d centroid = weighted / area;
  return ArmSection{at + centroid.x() * u + centroid.y() * v,
                    convex_hull_perimeter(std::move(points)), 0};
}

// The arm's tip: its vertex farthest from the shoulder joint, among the
// vertices connected to the arm's start without rising to its level (where
// arm and torso part); a T-pose arm barely dips below its armpit: then
// those beyond the armpit's reach, connected to the outermost vertex.
Vector3d arm_tip(BodyScan& scan, int side, const ArmStart& start, const Vector3d& joint,
                 const Landmarks& l) {
  const TriangleMesh& body = scan.mesh();
  const double H = scan.height(), cx = scan.centre_x();
  const std::vector<std::vector<int>> neighbours = vertex_neighbours(body);
  auto farthest = [&](const std::vector<int>& part) {
    Vector3d best = joint;
    for (int i : part)
      if ((body.positions[static_cast<std::size_t>(i)] - joint).norm() > (best - joint).norm())
        best = body.positions[static_cast<std::size_t>(i)];
    return best;
  };
  Vector3d tip = joint;
  if (start.outside) {
    const double cut_y = start.outside->y();
    const std::vector<int> arm = connected_part(body, neighbours, *start.outside, [&](int i) {
      return body.positions[static_cast<std::size_t>(i)].y() < cut_y;
    });
    for (int i : arm)
      if (side * (body.positions[static_cast<std::size_t>(i)].x() - cx) <= 0)
        throw LandmarkNotFound({"elbow" + suffix(side), "wrist" + suffix(side)},
                               "the arm touches the body below its armpit");
    tip = farthest(arm);
  }
  if ((tip - joint).norm() < 0.2 * H) {
    const double armpit_reach = side * (l.at("armpit" + suffix(side)).x() - cx);
    Vector3d outermost = joint;
    for (const Vector3d& p : body.positions)
      if (side * (p.x() - outermost.x()) > 0) outermost = p;
    tip = farthest(connected_part(body, neighbours, outermost, [&](int i) {
      return side * (body.positions[static_cast<std::size_t>(i)].x() - cx) > armpit_reach;
    }));
  }
  return tip;
}

}  // namespace

void find_arm(BodyScan& scan, int side, const ArmStart& start, Landmarks& l) {
  const std::vector<std::string> names = {"elbow" + suffix(side), "wrist" + suffix(side)};
  const double H = scan.height();
  const Vector3d shoulder = l.at("shoulder" + suffix(side));
  const Vector3d joint = shoulder - Vector3d(side * 0.015 * H, 0.025 * H, 0);
  const Vector3d tip = arm_tip(scan, side, start, joint, l);
  const double length = (tip - joint).norm();
  if (length < 0.2 * H) throw LandmarkNotFound(names, "no arm reaching away from the shoulder");
  // The centre line from the armpit (T-pose: a quarter of the way to the
  // tip) in steps of 1% of the height, each point the centroid of the
  // section across the current direction; where a plane still cuts the
  // arm's join with the torso, straight on, up to 4 steps.
  const Vector3d from = start.centroid && (*start.centroid - joint).norm() < 0.5 * length
                            ? *start.centroid
                            : Vector3d(joint + 0.25 * (tip - joint));
  std::vector<ArmSection> line{{joint, 0, 0}, {from, 0, (from - joint).norm()}};
  const double step = 0.01 * H;
  Vector3d direction = (tip - from).normalized();
  Vector3d probe = from;
  for (int i = 0, misses = 0; i < 400 && misses < 4; ++i) {
    probe += step * direction;
    const auto next = arm_section(scan, probe, direction);
    if (!next) {
      ++misses;
      continue;
    }
    misses = 0;
    const ArmSection& last = line.back();
    const Vector3d move = next->centre - last.centre;
    if (move.dot(direction) < 0.5 * step) break;
    direction = move.normalized();
    line.push_back({next->centre, next->girth, last.arc + move.norm()});
    probe = next->centre;
  }
  const double arm_length = line.back().arc + (tip - line.back().centre).norm();
  // The forearm narrows to the wrist and the hand is about as thin for a
  // while: the first section from the elbow within 3% of the thinnest
  // between 60% and 86% of the arm's length.
  double thinnest = std::numeric_limits<double>::max();
  for (const ArmSection& a : line)
    if (a.arc >= 0.60 * arm_length && a.arc <= 0.86 * arm_length)
      thinnest = std::min(thinnest, a.girth);
  if (thinnest == std::numeric_limits<double>::max()) {
    throw LandmarkNotFound(names, "no sections along the forearm");
  }
  std::size_t wrist = 0;
  while (!(line[wrist].arc >= 0.60 * arm_length && line[wrist].girth <= 1.03 * thinnest)) ++wrist;
  l.points["wrist" + suffix(side)] = line[wrist].centre;
  // The elbow 55% of the way from the joint to the wrist (upper arm 0.186,
  // forearm 0.146 of the height; Drillis & Contini 1966).
  const double elbow_arc = 0.55 * line[wrist].arc;
  std::size_t after = 1;
  while (line[after].arc < elbow_arc) ++after;
  const ArmSection& a = line[after - 1];
  const ArmSection& b = line[after];
  const double t = (elbow_arc - a.arc) / std::max(b.arc - a.arc, 1e-12);
  l.points["elbow" + suffix(side)] = a.centre + t * (b.centre - a.centre);
  // The upper arm's girth: its fullest section from the armpit to the
  // elbow, the fuller arm's.
  double upper_arm = 0;
  for (std::size_t i = 2; i < after; ++i) upper_arm = std::max(upper_arm, line[i].girth);
  double& fullest = l.girths_cm["upper_arm"];
  fullest = std::max(fullest, 100 * upper_arm);
}

}  // namespace toile
