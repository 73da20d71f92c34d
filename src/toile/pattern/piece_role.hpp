#pragma once
// What a pattern piece is, read from its name as pattern makers and CAD
// systems write them ("left_ftorso", "lbsleeve", "pant_f_l", "Rback",
// "skirt_front", "wb_back"): the body part it dresses, the side of the body
// it lies on, and whether it is a band (waistband, cuff, collar). The
// placement arranges pieces that carry no placement of their own by it, and
// the drape's checks look for each sleeve round its arm and each trouser leg
// round its leg.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "toile/pattern/garment.hpp"

namespace toile {

/// A part of the body, as garments divide it.
enum class BodyPart { kTorso, kLeftArm, kRightArm, kLeftLeg, kRightLeg, kHead };

/// "torso", "left_arm", "right_arm", "left_leg", "right_leg", "head".
std::string_view body_part_name(BodyPart part);

struct PieceRole {
  /// The body part: kTorso for bodices, skirts and bands; an arm for a
  /// sleeve, a leg for a trouser leg; nothing when the name does not say
  /// (a sleeve of no side, a leg of no side).
  std::optional<BodyPart> part;
  PieceSide side = PieceSide::kFront;  ///< front unless the name says back
  bool band = false;                   ///< a waistband, cuff, collar or other band
  bool sleeve = false, leg = false;    ///< the name says sleeve / trouser leg
  std::optional<int> left_right;       ///< +1 the body's left, −1 its right, when named
};

/// The lowercase words of a name: split at anything but letters and digits
/// and where lower case turns to upper ("Lfront" → "l", "front").
std::vector<std::string> name_words(std::string_view name);

/// The role of a piece from its name's words: back when a word is "back",
/// "bck", "bk", "b", contains "back", or is "b"/"lb"/"rb" followed by a part
/// (torso, sleeve, skirt, bodice, panel, hood, yoke, leg, collar, cuff,
/// pocket) as in "left_btorso", "lbsleeve", "sleeve_b"; a sleeve when a word
/// contains "sleeve" (or is "slv"); a trouser leg when one is "pant", "pants",
/// "trouser", "trousers", "leg" or "legs" (a skirt's "left" panel is no leg);
/// a band for "wb", "waistband", "band", "cuff", "collar", "belt", "binding"; the body's
/// left for "left", "l" or a leading "l" before a part ("lbsleeve",
/// "lfront"), right likewise. A sleeve or leg of no named side has no part.
PieceRole piece_role(std::string_view name);

}  // namespace toile
