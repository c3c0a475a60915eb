#pragma once
/// INMESH card-image decks (the INMESH report's Appendix A; docs/decks.md).
///
/// Free-format numbers (blanks or commas, any line breaks between numbers).
/// Initial run (INT = 0): card (1) E1 E2 MAX RF INT, then per segment card (2)
/// NSEG IL JL and four cards (3) NSID NTYP MSEG MSID KSEG KSID, each followed by
/// its card (4) data -- IL or JL (x, y) pairs -- when NTYP != 0.
/// Restart run (INT = 1): card (1) and any number of cards (5) NSEG NSID KSEG KSID.
/// Errors name the file, the line and the card, segment and side being read.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// Card (5): redefine the controlling side of one segment side.
struct ControlModification {
  int nseg = 0;
  int nsid = 0;
  int kseg = 0;
  int ksid = 0;
  int line = 0;
};

struct Deck {
  GridSpec spec;       ///< for an initial run: the complete problem; for a restart: sor only
  bool restart = false;  ///< INT = 1
  std::vector<ControlModification> modifications;  ///< cards (5) of a restart run
};

/// Parses deck text; `source` names it in messages. Throws InputError (all structural
/// problems it can find in one pass stop at the first unreadable card).
Deck parse_deck(std::string_view text, const std::string& source);
/// Reads and parses a deck file.
Deck read_deck(const std::filesystem::path& file);
/// Writes a spec as an initial-run deck (normal-order data, NTYP sign kept positive).
std::string format_deck(const GridSpec& spec);

}  // namespace segwave::grid
