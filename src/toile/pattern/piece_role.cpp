#include "toile/pattern/piece_role.hpp"

#include <array>
#include <cctype>

namespace toile {
namespace {

constexpr std::array<std::string_view, 11> kParts = {"torso",  "sleeve", "skirt", "bodice",
                                                     "panel",  "hood",   "yoke",  "leg",
                                                     "collar", "cuff",   "pocket"};

bool is_part(std::string_view w) {
  for (const std::string_view part : kParts) {
    if (w == part) return true;
  }
  return false;
}

// "lbsleeve" → ("l", "bsleeve"); "lfront" → ("l", "front"); "left" → none.
std::optional<int> leading_side(std::string_view& w) {
  if (w.size() < 2 || (w[0] != 'l' && w[0] != 'r')) return std::nullopt;
  const std::string_view rest = w.substr(1);
  const bool before_part =
      is_part(rest) ||
      ((rest.starts_with('b') || rest.starts_with('f')) && is_part(rest.substr(1))) ||
      rest == "front" || rest == "back";
  if (!before_part) return std::nullopt;
  const int side = w[0] == 'l' ? 1 : -1;
  w = rest;
  return side;
}

bool is_back(std::string_view w) {
  if (w == "b" || w == "bk" || w == "bck" || w.find("back") != std::string_view::npos) return true;
  // "btorso", "bsleeve": b, then a part.
  return w.starts_with('b') && is_part(w.substr(1));
}

}  // namespace

std::string_view body_part_name(BodyPart part) {
  switch (part) {
    case BodyPart::kTorso:
      return "torso";
    case BodyPart::kLeftArm:
      return "left_arm";
    case BodyPart::kRightArm:
      return "right_arm";
    case BodyPart::kLeftLeg:
      return "left_leg";
    case BodyPart::kRightLeg:
      return "right_leg";
    case BodyPart::kHead:
      return "head";
  }
  return "torso";
}

std::vector<std::string> name_words(std::string_view name) {
  std::vector<std::string> words(1);
  char previous = ' ';
  for (const char c : name) {
    const auto uc = static_cast<unsigned char>(c);
    if (!std::isalnum(uc)) {
      if (!words.back().empty()) words.emplace_back();
    } else {
      if (std::isupper(uc) && std::islower(static_cast<unsigned char>(previous)) &&
          !words.back().empty()) {
        words.emplace_back();
      }
      words.back() += static_cast<char>(std::tolower(uc));
    }
    previous = c;
  }
  if (words.back().empty()) words.pop_back();
  return words;
}

PieceRole piece_role(std::string_view name) {
  PieceRole role;
  const std::vector<std::string> words = name_words(name);
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::string_view w = words[i];
    // A single "l" or "r" before "front"/"back" or a part ("L", "front"
    // from "Lfront") is a side, as is one at the end ("pant_f_l").
    if ((w == "l" || w == "r") &&
        (i + 1 == words.size() || is_part(words[i + 1]) || words[i + 1] == "front" ||
         words[i + 1] == "back" || words[i + 1] == "f" || words[i + 1] == "b")) {
      role.left_right = w == "l" ? 1 : -1;
      continue;
    }
    if (w == "left") role.left_right = 1;
    if (w == "right") role.left_right = -1;
    if (const std::optional<int> side = leading_side(w)) role.left_right = side;
    if (is_back(w)) role.side = PieceSide::kBack;
    if (w.find("sleeve") != std::string_view::npos || w == "slv") role.sleeve = true;
    if (w == "pant" || w == "pants" || w == "trouser" || w == "trousers" || w == "leg" ||
        w == "legs") {
      role.leg = true;
    }
    if (w == "wb" || w == "waistband" || w == "band" || w == "cuff" || w == "collar" ||
        w == "belt" || w == "binding") {
      role.band = true;
    }
    if (w == "hood") role.part = BodyPart::kHead;
  }
  if (role.sleeve || role.leg) {
    role.part.reset();
    if (role.left_right) {
      const bool left = *role.left_right > 0;
      role.part = role.sleeve ? (left ? BodyPart::kLeftArm : BodyPart::kRightArm)
                              : (left ? BodyPart::kLeftLeg : BodyPart::kRightLeg);
    }
  } else if (!role.part) {
    role.part = BodyPart::kTorso;
  }
  return role;
}

}  // namespace toile
