#pragma once
// Assemblies as pictures (thesis Fig. 2.6, 7.6): one SVG drawing per assembly, each bolt a
// row from its head to its end with the parts on it in order, in their catalogue colours. A
// part on several bolts (a bar with two bolts through it, a cube taking two) appears on each
// of their rows with the same number, joined by a dashed line. Every shape has a <title>
// naming its part ("red-round-bolt#1"), so a browser shows it on hover. Self-contained text:
// the web view shows it inline and a report (eval/, issue 15) can embed it in an HTML file.
// Pure text from the structure: it lives here so that every module above can draw with it.
//
//   auto svg = assembly_svg("(red-round-bolt#1 wood-bar3#2 yellow-cube#3)");
//   // "<svg xmlns=… class="assembly" …><g><title>red-round-bolt#1</title><circle …/>…</svg>"
//
// Shapes, seen from the side with the bolt horizontal: round-bolt a round head, hexagon-bolt a
// hexagonal one, bars/fellies upright beams (length by holes), socket and cube blocks, ring a
// thin disc edge-on, rhomb-nut a diamond.

#include <string>
#include <string_view>

#include "werkbank/assembly/assembly.hpp"
#include "werkbank/core/result.hpp"

namespace werkbank::assembly {

struct AssemblySvgOptions {
  double scale = 1.0;   // 1: a bolt row is 44 px high, a cube 22 px wide
  bool numbers = true;  // number the parts that sit on more than one bolt
};

// The drawing of `assembly` (a part, a partial or a complete assembly).
std::string assembly_svg(const Assembly& assembly, const AssemblySvgOptions& options = {});
// The drawing of an assembly in the assembly notation; the parser's error otherwise.
Result<std::string> assembly_svg(std::string_view notation, const AssemblySvgOptions& options = {});

// `text` with & < > " as XML entities, for SVG and HTML text and attributes.
std::string xml_escape(std::string_view text);

// The CSS colour the pictures give a catalogue colour word ("wood" -> "#c8a165"); grey for a
// word the catalogue does not have.
std::string_view colour_css(std::string_view colour);

}  // namespace werkbank::assembly
