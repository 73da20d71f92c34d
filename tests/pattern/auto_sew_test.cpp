#include "toile/pattern/auto_sew.hpp"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_util.hpp"
#include "toile/pattern/freesewing.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {
namespace {

// A true seam's side: any of some pieces, and its two ends (cm; null:
// anywhere), as tests/pattern/data/true_seams.json writes them.
struct TrueSide {
  std::vector<std::string> pieces;
  std::vector<std::optional<Vec2>> ends;
};
struct TrueSeam {
  std::string what;
  TrueSide a, b;
};

TrueSide true_side(const nlohmann::json& j) {
  TrueSide s;
  if (j["piece"].is_array()) {
    for (const auto& p : j["piece"]) s.pieces.push_back(p.get<std::string>());
  } else {
    s.pieces.push_back(j["piece"].get<std::string>());
  }
  for (const auto& e : j["ends"]) {
    s.ends.push_back(e.is_null()
                         ? std::nullopt
                         : std::optional<Vec2>(Vec2(e[0].get<double>(), e[1].get<double>())));
  }
  return s;
}

// Whether a sewn side is the true one: one of its pieces, each given end
// within 2 cm of one of the span's ends.
bool matches(const TrueSide& t, const Garment& g, const SeamSide& side) {
  if (std::find(t.pieces.begin(), t.pieces.end(), side.piece) == t.pieces.end()) return false;
  const Piece& p = *g.find_piece(side.piece);
  const Vec2 from = p.outline[static_cast<std::size_t>(side.span.from)];
  const Vec2 to = p.outline[static_cast<std::size_t>(side.span.to)];
  for (const auto& end : t.ends) {
    if (end && (*end - from).norm() > 2.0 && (*end - to).norm() > 2.0) return false;
  }
  return true;
}

struct Score {
  int right = 0, wrong = 0, truth = 0;
  double recall() const { return truth ? double(right) / truth : 1.0; }
};

// Each sewn seam right when it is a true seam not already matched; a true
// seam with no ends given on either side (a waistband onto a piece's waist,
// which the darts break into several edges) matches every part of it.
Score score(const AutoSewing& sewn, const std::vector<TrueSeam>& truth) {
  Score s;
  s.truth = static_cast<int>(truth.size());
  std::vector<bool> found(truth.size(), false);
  for (const SeamProposal& p : sewn.chosen) {
    bool right = false;
    for (std::size_t k = 0; k < truth.size() && !right; ++k) {
      const TrueSeam& t = truth[k];
      const Garment& g = sewn.garment;
      const auto open = [](const TrueSide& x) {
        return std::none_of(x.ends.begin(), x.ends.end(),
                            [](const auto& e) { return e.has_value(); });
      };
      const bool many = open(t.a) && open(t.b);
      if ((!found[k] || many) && ((matches(t.a, g, p.seam.a) && matches(t.b, g, p.seam.b)) ||
                                  (matches(t.a, g, p.seam.b) && matches(t.b, g, p.seam.a)))) {
        found[k] = right = true;
      }
    }
    if (!right) {
      ++s.wrong;
      std::printf("    wrong: %s (%s)\n", p.seam.name.c_str(), p.reason.c_str());
    }
  }
  s.right = static_cast<int>(std::count(found.begin(), found.end(), true));
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (!found[k]) std::printf("    missed: %s\n", truth[k].what.c_str());
  }
  return s;
}

// The built-in samples with their seams taken away: sewn again, each of
// their seams found, no other.
TEST(AutoSew, TheSamplesWithTheirSeamsRemovedAreSewnAgain) {
  for (const std::string& name : sample_garment_names()) {
    Garment g = make_sample_garment(name);
    std::vector<TrueSeam> truth;
    for (const Seam& s : g.seams) {
      // A sleeve's side: either sleeve, either half of its cap (they are
      // mirror images: which goes where geometry cannot tell).
      std::vector<std::string> sleeves;
      for (const Piece& p : g.pieces) {
        if (p.name.find("sleeve") != std::string::npos) sleeves.push_back(p.name);
      }
      const bool cap = g.find_piece(s.a.piece)->name.find("sleeve") != std::string::npos
                           ? g.find_piece(s.b.piece)->name.find("sleeve") == std::string::npos
                           : g.find_piece(s.b.piece)->name.find("sleeve") != std::string::npos;
      const auto side = [&](const SeamSide& x) {
        const Piece& p = *g.find_piece(x.piece);
        if (cap && x.piece.find("sleeve") != std::string::npos) {
          return TrueSide{sleeves, {std::nullopt, std::nullopt}};
        }
        return TrueSide{{x.piece},
                        {p.outline[static_cast<std::size_t>(x.span.from)],
                         p.outline[static_cast<std::size_t>(x.span.to)]}};
      };
      truth.push_back({s.name, side(s.a), side(s.b)});
    }
    g.seams.clear();
    g.constraints.clear();
    std::printf("  %s:\n", name.c_str());
    const Score s = score(sew_automatically(g), truth);
    std::printf("  %s: %d of %d true seams, %d wrong\n", name.c_str(), s.right, s.truth, s.wrong);
    EXPECT_GE(s.recall(), 0.95) << name;
    EXPECT_EQ(s.wrong, 0) << name;
  }
}

// The FreeSewing drafts against the seams written by hand for them.
TEST(AutoSew, TheFreeSewingDraftsAreSewnAsAPatternMakerWould) {
  if (test::shared_data().empty()) GTEST_SKIP() << "no ../shared/data";
  const auto dir = test::shared_data() / "patterns" / "freesewing";
  const nlohmann::json all = nlohmann::json::parse(
      std::ifstream(std::string(TOILE_SOURCE_DIR) + "/tests/pattern/data/true_seams.json"));
  int wrong = 0, right = 0, truths = 0;
  for (const auto& [file, seams] : all.items()) {
    if (file == "about") continue;
    std::vector<TrueSeam> truth;
    for (const auto& t : seams) truth.push_back({t["what"], true_side(t["a"]), true_side(t["b"])});
    const Garment g = load_freesewing(dir / file, nullptr).garments.at(0);
    std::printf("  %s:\n", file.c_str());
    const Score s = score(sew_automatically(g), truth);
    std::printf("  %s: %d of %d true seams, %d wrong\n", file.c_str(), s.right, s.truth, s.wrong);
    wrong += s.wrong;
    right += s.right;
    truths += s.truth;
  }
  std::printf("  all: %d of %d true seams (%.0f%%), %d wrong\n", right, truths,
              100.0 * right / truths, wrong);
  EXPECT_GE(right, truths * 95 / 100);
  // The one disagreement with the hand-written seams: Penelope's waistband,
  // sewn all round the waist, is closed into a ring at its ends, which the
  // seams written for it leave open (at the zip).
  EXPECT_LE(wrong, 1);
}

}  // namespace
}  // namespace toile
