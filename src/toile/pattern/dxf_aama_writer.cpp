// DXF-AAMA out (docs/formats/dxf-aama.md): R12 ASCII, one block per piece and
// size, METRIC (mm), in the layers parse_dxf_aama() reads.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include <Eigen/Geometry>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/dxf_aama.hpp"

namespace toile {
namespace {

// The decimal digits of x (shortest round trip) times ten, in fixed notation.
std::string times_ten(double x) {
  char text[40];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, x, std::chars_format::scientific);
  const std::string s(text, end);  // "-1.2345e+01"
  const std::size_t e = s.find('e');
  const int exponent = std::stoi(s.substr(e + 1)) + 1;
  const bool negative = s.front() == '-';
  std::string digits;
  for (char c : s.substr(negative ? 1 : 0, e - (negative ? 1 : 0))) {
    if (c != '.') digits += c;
  }
  if (digits == "0") return "0";
  const int n = static_cast<int>(digits.size());
  std::string fixed;
  if (exponent < -8 || exponent > 20) {
    fixed = digits.substr(0, 1) + (n > 1 ? "." + digits.substr(1) : "") + "e" +
            std::to_string(exponent);
  } else if (exponent >= n - 1) {
    fixed = digits + std::string(static_cast<std::size_t>(exponent - (n - 1)), '0');
  } else if (exponent >= 0) {
    fixed = digits.substr(0, static_cast<std::size_t>(exponent + 1)) + "." +
            digits.substr(static_cast<std::size_t>(exponent + 1));
  } else {
    fixed = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  }
  return (negative ? "-" : "") + fixed;
}

class DxfWriter {
 public:
  void group(int code, std::string_view value) {
    out_ += std::to_string(code);
    out_ += '\n';
    out_ += value;
    out_ += '\n';
  }
  void number(int code, double v) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v);  // shortest round trip
    group(code, std::string_view(text, static_cast<std::size_t>(end - text)));
  }
  void point(const Vec2& cm, int x_code = 10) {
    length(x_code, cm.x());
    length(x_code + 10, cm.y());
  }
  // A length in cm as mm: its shortest round-trip decimal with the point
  // moved one place, so no rounding (the reader moves it back).
  void length(int code, double cm) {
    if (!std::isfinite(cm))
      throw OutputError("cannot write a length of " + std::to_string(cm) + " cm");
    group(code, times_ten(cm));
  }
  // A text as its own value line, read back as written: no line breaks or
  // other control characters, no spaces at the ends (the reader trims them).
  void text(const std::string& layer, const std::string& value, const Vec2& at) {
    const bool control = std::any_of(value.begin(), value.end(),
                                     [](char c) { return static_cast<unsigned char>(c) < 0x20; });
    if (control || (!value.empty() && (std::isspace(static_cast<unsigned char>(value.front())) ||
                                       std::isspace(static_cast<unsigned char>(value.back()))))) {
      throw OutputError("cannot write the text '" + value +
                        "' to DXF: a control character or a space at its end would not read back");
    }
    group(0, "TEXT");
    group(8, layer);
    point(at);
    number(40, 10.0);  // height, mm
    group(1, value);
  }
  void polyline(const std::string& layer, const std::vector<Vec2>& points, bool closed) {
    group(0, "POLYLINE");
    group(8, layer);
    group(66, "1");
    group(70, closed ? "1" : "0");
    for (const Vec2& v : points) {
      group(0, "VERTEX");
      group(8, layer);
      point(v);
    }
    group(0, "SEQEND");
    group(8, layer);
  }
  void point_entity(const std::string& layer, const Vec2& at) {
    group(0, "POINT");
    group(8, layer);
    point(at);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

const char* notch_layer(NotchKind kind) {
  switch (kind) {
    case NotchKind::kSlit:
      return "4";
    case NotchKind::kT:
      return "80";
    case NotchKind::kCastle:
      return "81";
    case NotchKind::kCheck:
      return "82";
    case NotchKind::kU:
      return "83";
  }
  return "4";
}

// A block name DXF accepts (none of <>/\":;?*|=`), unique.
std::string block_name(const std::string& piece, const std::string& size,
                       std::set<std::string>& taken) {
  std::string base;
  for (char c : piece + (size.empty() ? "" : "_" + size)) {
    base += std::string_view("<>/\\\":;?*|=`").find(c) == std::string_view::npos ? c : '_';
  }
  std::string name = base;
  for (int k = 2; !taken.insert(name).second; ++k) name = base + "_" + std::to_string(k);
  return name;
}

void write_piece(DxfWriter& w, const Piece& p, const std::string& size, const std::string& block) {
  w.group(0, "BLOCK");
  w.group(8, "1");
  w.group(2, block);
  w.group(70, "0");
  w.length(10, 0.0);
  w.length(20, 0.0);
  Eigen::AlignedBox2d box;
  for (const Vec2& v : p.outline) box.extend(v);
  const Vec2 label = box.center();
  w.text("1", "Piece Name: " + p.name, label);
  if (!size.empty()) w.text("1", "Size: " + size, label);
  w.text("1", "Quantity: " + std::to_string(p.quantity) + "," + std::to_string(p.quantity_mirrored),
         label);
  if (!p.material.empty()) w.text("1", "Material: " + p.material, label);
  const bool has_cut = !p.cut_outline.empty();
  w.polyline("1", has_cut ? p.cut_outline : p.outline, true);
  if (!has_cut) {
    std::set<int> corners;
    for (const NamedEdge& e : p.edges) corners.insert({e.span.from, e.span.to});
    for (int v : corners) w.point_entity("2", p.outline[static_cast<std::size_t>(v)]);
  }
  for (const Notch& n : p.notches) {
    w.point_entity(notch_layer(n.kind), n.at_cm);
    if (n.depth_cm != 0) w.length(30, n.depth_cm);
    if (n.width_cm != 0) w.length(39, n.width_cm);
    w.number(50, n.angle_deg);
  }
  // The grain line through the piece's middle, a third of its height long,
  // pointing along the grain.
  const double g = p.grain_deg * M_PI / 180.0;
  const Vec2 half = box.sizes().y() / 6.0 * Vec2(-std::sin(g), std::cos(g));
  w.group(0, "LINE");
  w.group(8, "7");
  w.point(label - half, 10);
  w.point(label + half, 11);
  for (const auto& line : p.internal_lines) w.polyline("8", line, false);
  for (const Vec2& d : p.drill_holes) w.point_entity("13", d);
  if (has_cut) w.polyline("14", p.outline, true);
  w.group(0, "ENDBLK");
  w.group(8, "1");
}

void check_sizes_of_one_style(const std::vector<Garment>& sizes) {
  if (sizes.empty()) throw OutputError("no garment to write as DXF-AAMA");
  std::set<std::string> seen;
  for (const Garment& g : sizes) {
    if (g.name != sizes.front().name) {
      throw OutputError("DXF-AAMA holds one style, but the pattern has garments '" +
                        sizes.front().name + "' and '" + g.name + "'; write one at a time");
    }
    if (g.size.empty() != sizes.front().size.empty()) {
      throw OutputError("garment '" + g.name +
                        "' is given with and without a size; a DXF-AAMA "
                        "file's unsized pieces are read as its sample size");
    }
    if (!seen.insert(g.size).second) {
      throw OutputError("garment '" + g.name + "' is given twice in size '" + g.size +
                        "'; a DXF-AAMA file holds each size once");
    }
  }
}

void list_dropped(const std::vector<Garment>& sizes, std::vector<std::string>& dropped) {
  std::size_t seams = 0, edges = 0, placed = 0, constraints = 0;
  bool fabric = false;
  for (const Garment& g : sizes) {
    seams += g.seams.size();
    constraints += g.constraints.size();
    fabric = fabric || !g.fabric.empty() || !g.placed_for.empty();
    for (const Piece& p : g.pieces) {
      edges += p.edges.size();
      placed += p.arrangement || p.translation_cm ? 1 : 0;
    }
  }
  const auto add = [&](std::size_t n, const char* what) {
    if (n > 0) dropped.push_back(std::to_string(n) + " " + what);
  };
  add(seams, "seam(s)");
  add(edges, "edge name(s) (their ends kept as turn points, but on pieces with a cut line)");
  add(placed, "piece placement(s) on the body");
  add(constraints, "constraint point(s)");
  if (fabric) dropped.push_back("the garment's fabric and the body it was placed for");
}

}  // namespace

std::string dxf_aama_text(const std::vector<Garment>& sizes, std::vector<std::string>* dropped) {
  check_sizes_of_one_style(sizes);
  if (dropped) list_dropped(sizes, *dropped);
  DxfWriter w;
  w.group(999, "ANSI/AAMA-292 pattern written by Toile");
  w.group(0, "SECTION");
  w.group(2, "HEADER");
  w.group(9, "$ACADVER");
  w.group(1, "AC1009");
  w.group(0, "ENDSEC");
  w.group(0, "SECTION");
  w.group(2, "BLOCKS");
  std::set<std::string> taken;
  std::vector<std::string> blocks;
  for (const Garment& g : sizes) {
    for (const Piece& p : g.pieces) {
      blocks.push_back(block_name(p.name, g.size, taken));
      write_piece(w, p, g.size, blocks.back());
    }
  }
  w.group(0, "ENDSEC");
  w.group(0, "SECTION");
  w.group(2, "ENTITIES");
  for (const std::string& b : blocks) {
    w.group(0, "INSERT");
    w.group(8, "1");
    w.group(2, b);
    w.number(10, 0.0);
    w.number(20, 0.0);
  }
  const Vec2 corner = Vec2::Zero();
  w.text("1", "Style Name: " + sizes.front().name, corner);
  if (!sizes.front().size.empty()) w.text("1", "Sample Size: " + sizes.front().size, corner);
  w.text("1", "Units: METRIC", corner);
  w.text("1", "Author: Toile", corner);
  w.group(0, "ENDSEC");
  w.group(0, "EOF");
  return w.take();
}

void save_dxf_aama(const std::vector<Garment>& sizes, const std::filesystem::path& path,
                   std::vector<std::string>* dropped) {
  write_file_atomically(path, dxf_aama_text(sizes, dropped));
}

}  // namespace toile
