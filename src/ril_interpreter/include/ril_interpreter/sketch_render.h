// Headless drawing of a sketch in the paper's style: the solid path of the moves, dashed
// notify lines, landmark icons with their names, junctions, the robot at the origin and the
// target. SVG is written as text, PNG with cairo (fonts from fontconfig, no network).
#pragma once

#include <string>

#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/sketch.h"

namespace ril_interpreter {

struct SketchRenderOptions {
  int width = 800;  // pixels; the height follows the sketch's aspect
  double margin = 70;
};

// The picture as an SVG document.
std::string sketchToSvg(const Sketch& sketch, const Lexicon& lexicon,
                        const SketchRenderOptions& options = {});

// Writes a PNG (path ends in .png) or an SVG (any other path). false and *error on failure.
bool renderSketch(const Sketch& sketch, const Lexicon& lexicon, const std::string& path,
                  const SketchRenderOptions& options, std::string* error);

}  // namespace ril_interpreter
