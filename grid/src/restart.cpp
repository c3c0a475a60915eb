#include "segwave/grid/restart.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/core/input_file.hpp"
#include "segwave/grid/number_text.hpp"

namespace segwave::grid {

void write_restart(const std::filesystem::path& file, const GridSpec& spec, const Linking& linking,
                   const Coordinates& xy) {
  // A later run starts from this file: durable, and either complete or the previous one.
  AtomicFile f(file, Durability::Durable);
  std::string text = "segwave-restart 1\n" + format_deck(spec) + "mesh\n";
  const auto blocks = grid_blocks(linking, xy);
  std::size_t points = 0;
  for (const auto& b : blocks) points += b.x.size();
  text.reserve(text.size() + 48 * points + 16 * blocks.size());
  for (const auto& b : blocks) {
    append_number(text, static_cast<long>(b.ni));
    text += ' ';
    append_number(text, static_cast<long>(b.nj));
    text += '\n';
    for (std::size_t k = 0; k < b.x.size(); ++k) {
      append_number(text, b.x[k]);
      text += ' ';
      append_number(text, b.y[k]);
      text += '\n';
    }
  }
  f.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  f.commit();
}

RestartState read_restart(const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::string content = read_input_file(file, "restart file");
  std::istringstream in(content);
  std::string header;
  std::getline(in, header);
  if (header.rfind("segwave-restart 1", 0) != 0)
    throw InputError(name, {name + ":1: not a segwave restart file (first line '" + header.substr(0, 60) + "')"});
  std::stringstream deck_text;
  std::string line;
  int line_no = 1, mesh_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line == "mesh") {
      mesh_line = line_no;
      break;
    }
    deck_text << line << '\n';
  }
  if (mesh_line == 0) throw InputError(name, {name + ": no 'mesh' section"});
  // The deck part starts at line 2 of the file; keep line numbers meaningful.
  std::string text(1, '\n');
  text += deck_text.str();
  Deck deck = parse_deck(text, name);
  if (deck.restart) throw InputError(name, {name + ":2: the stored deck is a restart deck (INT = 1), not a grid"});
  // The stored grid was valid when it was written; checking it again also bounds the mesh
  // sizes before the mesh is read.
  require_valid(deck.spec);
  RestartState st;
  st.spec = std::move(deck.spec);
  for (const SegmentSpec& seg : st.spec.segments) {
    Plot3dBlock b;
    if (!(in >> b.ni >> b.nj) || b.ni != seg.il || b.nj != seg.jl)
      throw InputError(name, {name + ": mesh block " + std::to_string(seg.number) + " should be " +
                              std::to_string(seg.il) + " x " + std::to_string(seg.jl)});
    const std::size_t n = static_cast<std::size_t>(b.ni) * static_cast<std::size_t>(b.nj);
    b.x.reserve(std::min(n, content.size() / 4));  // a point takes 4 bytes of text at least
    b.y.reserve(b.x.capacity());
    for (std::size_t k = 0; k < n; ++k) {
      double x = 0, y = 0;
      if (!(in >> x >> y) || !std::isfinite(x) || !std::isfinite(y))
        throw InputError(name, {name + ": mesh block " + std::to_string(seg.number) + ": point " +
                                std::to_string(k + 1) + " is missing or not a finite number"});
      b.x.push_back(x);
      b.y.push_back(y);
    }
    st.blocks.push_back(std::move(b));
  }
  return st;
}

void apply_control_modifications(GridSpec& spec, const std::vector<ControlModification>& cards,
                                 const std::string& source) {
  std::vector<std::string> problems;
  for (const ControlModification& c : cards) {
    const std::string at = source + ":" + std::to_string(c.line) + ": card (5) " + std::to_string(c.nseg) + " " +
                           std::to_string(c.nsid) + " " + std::to_string(c.kseg) + " " + std::to_string(c.ksid);
    if (c.nseg < 1 || c.nseg > spec.n_segments()) {
      problems.push_back(at + ": segment " + std::to_string(c.nseg) + " does not exist (1.." +
                         std::to_string(spec.n_segments()) + ")");
      continue;
    }
    if (c.nsid < 1 || c.nsid > 4) {
      problems.push_back(at + ": NSID = " + std::to_string(c.nsid) + " is not a side (1..4)");
      continue;
    }
    SideSpec& sd = spec.segment(c.nseg).side(static_cast<Side>(c.nsid));
    sd.kseg = c.kseg;
    sd.ksid = c.ksid;
    sd.line = c.line;
  }
  if (!problems.empty()) throw InputError(source, std::move(problems));
  require_valid(spec);
}

}  // namespace segwave::grid
