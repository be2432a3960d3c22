#pragma once
// Animation in a scene file (docs/scene-format.md, "Animation"): keyframed tracks of camera
// attributes, light-field transforms and uniform values, and ready-made camera paths (orbit,
// circle, lawnmower, dolly, focus pull). One validator serves the scene parser, the C++ API and
// the Python package; one evaluator serves `lsrender --frames`, the live window and Python. No GL.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/diagnostics/source.h"
#include "lightshop/scene/scene.h"

namespace lightshop::scene {

// Why `spec` cannot animate `scene`, if it cannot; else the checked track. The code is one of the
// scene codes (S0013–S0017) and `at` the span to blame.
struct TrackProblem {
  std::string_view code;
  Span at;
  std::string message;
};
struct TrackResult {
  std::optional<Track> track;
  std::optional<TrackProblem> problem;
};
TrackResult check_track(const Scene& scene, const TrackSpec& spec);

// The limit on keyframes, asked before any is read (the parser, Python): S0012 at `at` when
// `count` is over kMaxKeyframes.
std::optional<TrackProblem> keyframe_count_problem(std::size_t count, Span at = {});

// Checks `spec` and adds it to the scene's tracks (at most kMaxTracks, one track per attribute: a
// path counts as driving the attributes it moves). Nullopt when added.
std::optional<TrackProblem> add_track(Scene& scene, const TrackSpec& spec);

// The interpolated value of keyframes `keys` at time `t` (held before the first and after the last).
std::vector<double> track_value(const Track& track, double t);

// Sets every animated attribute of `scene` to its value at time `t` (seconds, what LiTime()
// returns). Evaluating is idempotent: the result depends on `t` alone, not on earlier calls.
// A problem when the camera the tracks give at `t` is impossible (the eye on the target).
std::optional<TrackProblem> animate(Scene& scene, double t);

// The end of the last key or path of the scene (0 without tracks): how long the animation lasts.
double animation_end(const Scene& scene);

// Drops the tracks that drive attribute `key` of camera `camera` (a `--set` of it pins it).
void pin_camera_attribute(Scene& scene, int camera, std::string_view key);

// The names `attribute` accepts in a light-field track.
const std::vector<std::string_view>& lightfield_track_attributes();
// The paths and each path's parameters.
const std::vector<std::string_view>& track_paths();

}  // namespace lightshop::scene
