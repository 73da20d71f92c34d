// Piece roles from names as the pattern datasets and CAD systems write them.

#include <gtest/gtest.h>

#include "toile/pattern/piece_role.hpp"

namespace toile {
namespace {

TEST(PieceRole, NamesGiveTheSide) {
  for (const char* back : {"back", "skirt_back", "wb_back", "Lback", "Rback", "top_back",
                           "left_btorso", "right_btorso", "left_sleeve_b", "lbsleeve", "rbsleeve",
                           "sleeveBck", "bk_panel", "pocketB", "pant_b_l"}) {
    EXPECT_EQ(piece_role(back).side, PieceSide::kBack) << back;
  }
  for (const char* front :
       {"front", "skirt_front", "left_ftorso", "lfsleeve", "rfsleeve", "left_hood", "right",
        "wb_front", "bodice", "belt", "Lfront", "pant_f_r"}) {
    EXPECT_EQ(piece_role(front).side, PieceSide::kFront) << front;
  }
}

TEST(PieceRole, SleevesAndLegsGoOnTheirSidesLimb) {
  const struct {
    const char* name;
    BodyPart part;
  } cases[] = {
      {"left_sleeve_f", BodyPart::kLeftArm},  {"right_sleeve_b", BodyPart::kRightArm},
      {"lbsleeve", BodyPart::kLeftArm},       {"rfsleeve", BodyPart::kRightArm},
      {"left_sleeve", BodyPart::kLeftArm},    {"SleeveRight", BodyPart::kRightArm},
      {"pant_f_l", BodyPart::kLeftLeg},       {"pant_b_r", BodyPart::kRightLeg},
      {"left_leg_front", BodyPart::kLeftLeg}, {"trousers_R_back", BodyPart::kRightLeg},
  };
  for (const auto& c : cases) {
    const PieceRole role = piece_role(c.name);
    ASSERT_TRUE(role.part) << c.name;
    EXPECT_EQ(*role.part, c.part) << c.name << " is " << body_part_name(*role.part);
  }
}

TEST(PieceRole, TorsoPiecesBandsAndWhatTheNameCannotTell) {
  // A skirt's side panels are no limbs; GPG's trouser pieces "Lfront" name
  // only a side, so their part is the torso's unless their placement says.
  for (const char* torso : {"front", "left", "right", "left_ftorso", "skirt_back", "wb_front",
                            "top_front", "Lfront", "yoke"}) {
    const PieceRole role = piece_role(torso);
    ASSERT_TRUE(role.part) << torso;
    EXPECT_EQ(*role.part, BodyPart::kTorso) << torso;
  }
  EXPECT_TRUE(piece_role("wb_back").band);
  EXPECT_TRUE(piece_role("collar").band);
  EXPECT_FALSE(piece_role("skirt_front").band);
  EXPECT_EQ(*piece_role("left_hood").part, BodyPart::kHead);
  EXPECT_FALSE(piece_role("sleeve").part) << "a sleeve of no side";
  EXPECT_EQ(piece_role("Lfront").left_right, 1);
  EXPECT_EQ(piece_role("rbsleeve").left_right, -1);
}

TEST(PieceRole, WordsSplitAtSeparatorsAndCaseChanges) {
  EXPECT_EQ(name_words("left_ftorso"), (std::vector<std::string>{"left", "ftorso"}));
  EXPECT_EQ(name_words("sleeveBck"), (std::vector<std::string>{"sleeve", "bck"}));
  EXPECT_EQ(name_words("--a  b--"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(name_words("").empty());
}

}  // namespace
}  // namespace toile
