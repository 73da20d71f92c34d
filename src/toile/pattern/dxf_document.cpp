#include "toile/pattern/dxf_document.hpp"

#include <iconv.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <memory>

#include "toile/error.hpp"

namespace toile {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

struct RawGroup {
  int code;
  std::string_view value;
  int line;
};

// The file's lines as code/value pairs.
std::vector<RawGroup> raw_groups(std::string_view bytes, const std::string& name) {
  constexpr std::string_view kBinarySentinel = "AutoCAD Binary DXF";
  if (bytes.substr(0, kBinarySentinel.size()) == kBinarySentinel) {
    throw InputError(name + ": a binary DXF; save it as ASCII DXF (DXF-AAMA files are ASCII)");
  }
  std::vector<RawGroup> groups;
  std::size_t at = 0;
  int line = 0;
  auto next_line = [&](std::string_view& out) {
    if (at >= bytes.size()) return false;
    const std::size_t end = bytes.find('\n', at);
    out = bytes.substr(at, end == std::string_view::npos ? bytes.size() - at : end - at);
    at = end == std::string_view::npos ? bytes.size() : end + 1;
    ++line;
    return true;
  };
  std::string_view code_text, value;
  while (next_line(code_text)) {
    const std::string_view code = trim(code_text);
    if (code.empty() && at >= bytes.size()) break;  // a final newline
    int c = 0;
    const auto [end, ec] = std::from_chars(code.data(), code.data() + code.size(), c);
    if (ec != std::errc() || end != code.data() + code.size() || code.empty()) {
      throw InputError(name + ":" + std::to_string(line) +
                       ": expected a group code (a whole number), found '" +
                       std::string(code.substr(0, 40)) + "'");
    }
    const int code_line = line;
    if (!next_line(value)) {
      throw InputError(name + ":" + std::to_string(code_line) +
                       ": the file ends after group code " + std::to_string(c) +
                       ", before its value (truncated?)");
    }
    groups.push_back({c, trim(value), code_line});
    if (groups.size() > 4 * kMaxDxfEntities) {
      throw InputError(name + ":" + std::to_string(line) + ": more than " +
                       std::to_string(4 * kMaxDxfEntities) + " groups; not a pattern file");
    }
  }
  return groups;
}

bool valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80         ? 0
                      : (c >> 5) == 6  ? 1
                      : (c >> 4) == 14 ? 2
                      : (c >> 3) == 30 ? 3
                                       : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) return false;
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) >> 6) != 2) return false;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

bool ascii(std::string_view s) {
  for (char c : s) {
    if (static_cast<unsigned char>(c) >= 0x80) return false;
  }
  return true;
}

// A text in `encoding` as UTF-8 (iconv); nothing when it does not decode.
std::optional<std::string> decode(std::string_view s, const std::string& encoding) {
  if (ascii(s) || encoding == "UTF-8") return std::string(s);
  const iconv_t cd = iconv_open("UTF-8", encoding.c_str());
  if (cd == reinterpret_cast<iconv_t>(-1)) return std::nullopt;
  const std::unique_ptr<void, int (*)(iconv_t)> closer(cd, iconv_close);
  std::string in(s), out(4 * s.size() + 4, '\0');
  char* src = in.data();
  char* dst = out.data();
  std::size_t left = in.size(), room = out.size();
  if (iconv(cd, &src, &left, &dst, &room) == static_cast<std::size_t>(-1)) return std::nullopt;
  out.resize(out.size() - room);
  return out;
}

// $DWGCODEPAGE's name (ANSI_1252, ANSI_936, …) as iconv's.
std::string iconv_name(std::string_view codepage) {
  std::string cp(trim(codepage));
  for (char& c : cp) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (cp.rfind("ANSI_", 0) == 0) cp = cp.substr(5);
  if (cp == "936") return "GBK";
  if (cp == "950") return "BIG5";
  if (cp == "932") return "SHIFT_JIS";
  if (cp == "949") return "CP949";
  if (!cp.empty() && std::isdigit(static_cast<unsigned char>(cp[0]))) return "CP" + cp;
  return cp;
}

std::string choose_encoding(std::string_view bytes, const std::vector<RawGroup>& groups) {
  if (valid_utf8(bytes)) return "UTF-8";
  for (std::size_t k = 0; k + 1 < groups.size(); ++k) {
    if (groups[k].code == 9 && groups[k].value == "$DWGCODEPAGE") {
      const std::string name = iconv_name(groups[k + 1].value);
      // A code page iconv knows.
      if (const iconv_t cd = iconv_open("UTF-8", name.c_str());
          cd != reinterpret_cast<iconv_t>(-1)) {
        iconv_close(cd);
        return name;
      }
    }
  }
  for (const RawGroup& g : groups) {
    if (!decode(g.value, "GBK")) return "CP1252";
  }
  return "GBK";
}

class Parser {
 public:
  Parser(std::vector<RawGroup> raw, std::string encoding, const std::string& name)
      : raw_(std::move(raw)), encoding_(std::move(encoding)), name_(name) {}

  DxfDocument parse() {
    DxfDocument doc;
    doc.encoding = encoding_;
    while (at_ < raw_.size()) {
      const RawGroup& g = raw_[at_];
      if (g.code == 0 && g.value == "EOF") break;
      if (g.code == 999) {  // a comment
        ++at_;
        continue;
      }
      expect(g.code == 0 && g.value == "SECTION", g, "0/SECTION");
      const int section_line = g.line;
      ++at_;
      if (at_ >= raw_.size() || raw_[at_].code != 2) fail(section_line, "a SECTION without a name");
      const std::string section(raw_[at_++].value);
      if (section == "HEADER") {
        read_header(doc, section_line);
      } else if (section == "BLOCKS") {
        read_blocks(doc, section_line);
      } else if (section == "ENTITIES") {
        doc.entities = read_entities(section_line, "ENDSEC");
        ++at_;
      } else {
        skip_section(section, section_line);
      }
    }
    return doc;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ": " + what);
  }
  void expect(bool ok, const RawGroup& g, const char* wanted) const {
    if (!ok) {
      fail(g.line, std::string("expected ") + wanted + ", found group " + std::to_string(g.code) +
                       " '" + std::string(g.value.substr(0, 40)) + "'");
    }
  }
  void unterminated(int line, const std::string& what) const {
    if (at_ >= raw_.size())
      fail(line, what + " is not closed: the file ends inside it (truncated?)");
  }
  DxfGroup cooked(const RawGroup& g) const {
    std::optional<std::string> text = decode(g.value, encoding_);
    if (!text) text = decode(g.value, "ISO-8859-1");  // a stray byte: every byte reads
    return {g.code, text ? *text : std::string(), g.line};
  }

  void skip_section(const std::string& section, int line) {
    while (at_ < raw_.size() && !(raw_[at_].code == 0 && raw_[at_].value == "ENDSEC")) ++at_;
    unterminated(line, "section " + section);
    ++at_;
  }

  void read_header(DxfDocument& doc, int line) {
    std::string variable;
    for (; at_ < raw_.size(); ++at_) {
      const RawGroup& g = raw_[at_];
      if (g.code == 0 && g.value == "ENDSEC") break;
      if (g.code == 9) {
        variable = cooked(g).value;
      } else if (!variable.empty() && !doc.header.count(variable)) {
        doc.header.emplace(variable, cooked(g));
      }
    }
    unterminated(line, "the HEADER section");
    ++at_;
  }

  void read_blocks(DxfDocument& doc, int line) {
    for (;;) {
      unterminated(line, "the BLOCKS section");
      const RawGroup& g = raw_[at_];
      if (g.code == 0 && g.value == "ENDSEC") break;
      expect(g.code == 0 && g.value == "BLOCK", g, "0/BLOCK or 0/ENDSEC");
      DxfBlock block;
      block.line = g.line;
      for (++at_; at_ < raw_.size() && raw_[at_].code != 0; ++at_) {
        if (raw_[at_].code == 2 && block.name.empty()) block.name = cooked(raw_[at_]).value;
      }
      block.entities = read_entities(block.line, "ENDBLK");
      // ENDBLK's own groups.
      for (++at_; at_ < raw_.size() && raw_[at_].code != 0; ++at_) {
      }
      doc.blocks.push_back(std::move(block));
    }
    ++at_;
  }

  // Entities up to a "0/end" group (left at it).
  std::vector<DxfEntity> read_entities(int line, const char* end) {
    std::vector<DxfEntity> out;
    for (;;) {
      unterminated(line, std::string(end == std::string_view("ENDBLK") ? "a block" : "a section") +
                             " opened here");
      const RawGroup& g = raw_[at_];
      if (g.code == 0 && (g.value == end || g.value == "ENDSEC")) {
        if (g.value != end)
          fail(g.line, std::string("ENDSEC before ") + end + " (block opened at line " +
                           std::to_string(line) + ")");
        return out;
      }
      expect(g.code == 0, g, "an entity (group 0)");
      DxfEntity e = read_entity();
      if (e.type == "POLYLINE") {
        while (at_ < raw_.size() && raw_[at_].code == 0 && raw_[at_].value == "VERTEX") {
          e.vertices.push_back(read_entity());
          count(e.line);
        }
        if (at_ >= raw_.size() || raw_[at_].value != "SEQEND") {
          fail(e.line, "a POLYLINE without its SEQEND (truncated?)");
        }
        read_entity();
      }
      count(e.line);
      out.push_back(std::move(e));
    }
  }

  DxfEntity read_entity() {
    DxfEntity e;
    e.type = std::string(raw_[at_].value);
    e.line = raw_[at_].line;
    for (++at_; at_ < raw_.size() && raw_[at_].code != 0; ++at_) {
      e.groups.push_back(cooked(raw_[at_]));
      if (e.groups.back().code == 8 && e.layer.empty()) e.layer = e.groups.back().value;
      if (e.groups.back().code == 90 && e.type == "LWPOLYLINE") {
        const double claimed = dxf_number(e.groups.back(), name_, e.type);
        if (claimed > static_cast<double>(kMaxDxfEntities)) {
          fail(e.groups.back().line, "an LWPOLYLINE claiming " + e.groups.back().value +
                                         " vertices (at most " + std::to_string(kMaxDxfEntities) +
                                         ")");
        }
      }
    }
    return e;
  }

  void count(int line) {
    if (++entities_ > kMaxDxfEntities) {
      fail(line, "more than " + std::to_string(kMaxDxfEntities) + " entities; not a pattern file");
    }
  }

  std::vector<RawGroup> raw_;
  std::string encoding_;
  const std::string& name_;
  std::size_t at_ = 0, entities_ = 0;
};

}  // namespace

const DxfGroup* DxfEntity::find(int code) const {
  for (const DxfGroup& g : groups) {
    if (g.code == code) return &g;
  }
  return nullptr;
}

double dxf_number(const DxfGroup& g, const std::string& file, const std::string& entity) {
  double v = 0;
  const char* begin = g.value.data();
  const char* end = begin + g.value.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [stop, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || stop != end || begin == end || !std::isfinite(v)) {
    throw InputError(file + ":" + std::to_string(g.line) + ": group " + std::to_string(g.code) +
                     " of a " + entity + " should be a number, found '" + g.value.substr(0, 40) +
                     "'");
  }
  return v;
}

std::optional<double> DxfEntity::number(int code, const std::string& file) const {
  const DxfGroup* g = find(code);
  if (!g) return std::nullopt;
  return dxf_number(*g, file, type);
}

DxfDocument parse_dxf(std::string_view bytes, const std::string& name) {
  std::vector<RawGroup> raw = raw_groups(bytes, name);
  if (raw.empty()) throw InputError(name + ": empty; not a DXF file");
  std::string encoding = choose_encoding(bytes, raw);
  return Parser(std::move(raw), std::move(encoding), name).parse();
}

}  // namespace toile
