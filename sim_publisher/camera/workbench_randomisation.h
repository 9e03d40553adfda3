#pragma once
// Domain randomisation of the workbench texture, so that an actor trained in simulation
// copes with a real bench (paper §7 names "fixed ground texture, path colour and thickness"
// as a limitation; the fix it suggests is to train with varied ones).
//
// Everything random is drawn from the caller's std::mt19937: the same seed gives the same
// texture, bit for bit.

#include <random>

#include "sim_publisher/camera/workbench.h"

namespace vpf::sim {

struct WorkbenchRandomisation {
  bool enabled = false;  // false: randomised_workbench() is draw_workbench(path, style)

  // Colours: each channel moves by a uniform integer in [−jitter, +jitter] (0–255 units),
  // independently for background and line. With the paper colours and ±25 the line stays
  // ≥ 60 units from the background in green and blue.
  int background_jitter = 25;
  int line_jitter = 25;

  // Line width: uniform in [min, max] for the whole path.
  double line_width_min_m = 0.004;
  double line_width_max_m = 0.014;

  // Lighting: the whole texture (line included) is multiplied by
  // 1 + gradient + blotches, both in relative units (0.15 = ±15 %).
  double gradient_amplitude = 0.15;  // linear ramp in a random direction (a lamp to one side)
  double blotch_amplitude = 0.10;    // smooth low-frequency patches (uneven light, stains)
  double blotch_size_m = 0.15;       // typical patch size

  // Grain: independent Gaussian noise per texel and channel, SD in 0–255 units. It is
  // fixed to the bench (moves with it in the image), unlike the camera's own noise.
  double grain_sd = 4.0;

  // Distractors: faint neutral smudges (darker or lighter than the background, never line
  // coloured), drawn under the line. Radii uniform in [2, 12] mm.
  int distractor_count = 0;
};

// Draws one random appearance of the style: colours and line width (the lighting, grain and
// distractors are drawn by randomised_workbench). Exposed so that callers can log it.
WorkbenchStyle randomised_style(const WorkbenchStyle& style, const WorkbenchRandomisation& random, std::mt19937& rng);

// The workbench with `path` drawn in a random appearance. Throws std::invalid_argument for
// inconsistent ranges (negative jitter, width min > max, ...).
WorkbenchTexture randomised_workbench(const task::Path& path, const WorkbenchStyle& style,
                                      const WorkbenchRandomisation& random, std::mt19937& rng);

}  // namespace vpf::sim
