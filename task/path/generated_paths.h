#pragma once
// Generated training paths [ours]: a random chain of straight runs and circular arcs, for
// training data whose shapes and curvatures vary from episode to episode (the paper trains
// on one fixed path, so a policy learns that path's curvatures and little else).
//   "generated"    a new path every episode, drawn from the episode's seed
//   "generated:S"  the one path of seed S (to evaluate or look at a given draw)
// Each path: 1.0-1.4 m long, waypoints 12 mm apart (as the extra test paths), runs of 4-15 cm,
// arcs of radius 5-30 cm turning 25-150 degrees either way, and corners of 20-70 degrees
// (like the paper's junction kinks, on an 8 mm radius so 1-2 waypoints), inside |x| <= 0.42 m,
// |y| <= 0.34 m of the bench, and never closer than 8 cm to a stretch of itself it left
// 15 cm or more before, so the 96 mm camera view shows one stretch of line. Deterministic
// per seed on every machine (std::mt19937_64 with our own uniform mapping).

#include <cstdint>
#include <optional>
#include <string>

#include "task/path/path.h"

namespace vpf::task {

inline constexpr double kGeneratedSpacingM = 0.012;

// The seed of a "generated" spec: the episode's for "generated", S for "generated:S";
// nullopt for any other spec. Throws std::invalid_argument for "generated:" + not a number.
std::optional<uint64_t> generated_path_seed(const std::string& spec, uint64_t episode_seed);

Path generated_path(uint64_t seed);

}  // namespace vpf::task
