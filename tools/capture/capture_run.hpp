#pragma once
// The measurement: one App, the level loaded once, every style rendered along the same camera
// path in interleaved rounds (A B C ... A B C ...). Per segment: `warmup` unrecorded frames,
// `frames` measured ones, then FRAMES_IN_FLIGHT unrecorded drain frames that collect the GPU
// times of the last measured frames (and, in round 0, the style's screenshot).

#include "capture_types.hpp"
#include "progress.hpp"

#include <ink/app/app.hpp>
#include <ink/core/result.hpp>

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ink::capture {

/// The scene a capture renders when --scene is not given: the sample game's courtyard (with its
/// walk, assets/levels/courtyard.walk).
std::filesystem::path default_scene();

/// The segment name that keeps the scene's own styles and outlines (each object as its level or
/// glTF extras made it) instead of drawing every object in one style; --outline does not apply.
inline constexpr const char* LEVEL_SEGMENT = "level";

/// Adds the styles (and passes) a capture measures to its App, before the scene loads.
using Plugins = std::function<void(app::App&)>;

/// The outline methods of an Options::outline list, each once, in order ("none" stays "none");
/// the error is the one line to print.
Result<std::vector<std::string>> parse_outline_list(const std::string& list);

/// Runs the capture of `styles` (names the plugins register), each under every outline of
/// opt.outline. Errors keep their kind (no device
/// / bad level / unknown style: exit 2; GPU or internal: exit 1). `stop` set (SIGINT) ends the
/// run with an error after the current frame.
Result<CaptureResult> run_capture(const Options& options, const std::vector<std::string>& styles,
                                  Progress& progress, const std::atomic<bool>& stop,
                                  const Plugins& plugins);

} // namespace ink::capture
