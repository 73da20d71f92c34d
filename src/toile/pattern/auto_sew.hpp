#pragma once
// Automatic sewing: the seams of a garment that has none (a DXF or
// FreeSewing pattern), proposed from what pattern makers rely on: edges of
// equal length, mirror-image shapes on pieces drawn face up, grain lines
// that agree once sewn, notches that meet, and a sleeve cap or a band that
// sews onto two edges joined by a seam already chosen. Each seam with a
// confidence. Specified in docs/algorithms.md, "Automatic sewing".

#include <string>
#include <vector>

#include "toile/pattern/garment.hpp"

namespace toile {

struct SeamProposal {
  Seam seam;
  double confidence = 0.0;  ///< 0–1
  std::string reason;       ///< what it rests on, for the user
};

struct AutoSewing {
  /// The garment with every piece's edges (its own, else found at its
  /// corners: e1, e2, …) and the chosen seams added to those it had.
  Garment garment;
  std::vector<SeamProposal> chosen;
  /// The best proposals left out, below the confidence asked for (at most
  /// one per edge), for a person to accept or reject.
  std::vector<SeamProposal> rejected;
};

/// The default confidence a proposal needs to be sewn.
inline constexpr double kDefaultMinSeamConfidence = 0.6;

/// Proposes and chooses the seams of a garment: each edge sewn at most once
/// (a split edge once per part), best first. Seams the garment has are
/// kept and their edges not proposed again.
AutoSewing sew_automatically(const Garment& garment,
                             double min_confidence = kDefaultMinSeamConfidence);

/// The piece's edges: its named edges, else the stretches between its
/// corners (where the outline turns by more than 40° within a centimetre
/// either side), named e1, e2, ….
std::vector<NamedEdge> edges_or_corners(const Piece& piece);

}  // namespace toile
