#pragma once
// What inkwell-capture measures and what its report is made of: the options, one record per
// measured frame, and the facts about the machine and the scene. See docs/capture.md.

#include <ink/gpu/readback.hpp>
#include <ink/scene/components.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ink::capture {

/// The command line, parsed.
struct Options {
    std::string scene; ///< level file; "" = default_scene()
    std::string walk;  ///< walk script; "" = <level>.walk beside it, "orbit" = none
    /// "orbit": the capture moves its own camera (the walk, or the orbit); "scene": the scene's
    /// own active camera, still (an authored view, e.g. the floor's framing from a scene file).
    std::string camera = "orbit";
    std::string styles = "all"; ///< "all" or a comma-separated list of style names
    int frames = 60;            ///< measured frames per style and round
    int warmup = 10;            ///< unrecorded frames before each measured segment
    int rounds = 2;             ///< times every style is measured, interleaved
    std::uint32_t width = 1280; ///< render size in pixels
    std::uint32_t height = 720;
    std::string device;     ///< "", "cpu", "gpu" or part of the device name
    std::uint32_t seed = 0; ///< phase of the camera orbit
    /// Comma list of none, hull, edges, both: every style is measured once with each (every
    /// object gets that outline); "style+method" names the segments with an outline.
    std::string outline = "none";
    float outline_width = 2.0f;           ///< pixels
    std::string outline_color = "000000"; ///< RRGGBB, display-referred
    std::string edges = "depth-normal";   ///< depth-normal or colour
    bool validate = false;                ///< Vulkan validation layer; any message fails the run
    std::string out;                      ///< report folder
};

/// One measured frame.
struct FrameRecord {
    std::uint32_t style = 0;          ///< index into CaptureResult::styles
    std::uint32_t round = 0;          ///< 0-based
    std::uint32_t frame = 0;          ///< 0-based index on the camera path
    std::uint64_t serial = 0;         ///< the Device frame serial (maps GPU samples to frames)
    std::int64_t cpu_ns = 0;          ///< FrameTimer frame time
    bool gpu_valid = false;           ///< whether the frame's GPU pass times arrived
    std::vector<std::int64_t> gpu_ns; ///< per CaptureResult::passes entry (when gpu_valid)
    std::uint32_t draws = 0;          ///< scene pass draws
    std::uint32_t pipeline_binds = 0; ///< scene pass pipeline binds
};

/// The deterministic camera path: a scripted first-person walk through the level (when it has
/// a walk script), else an orbit around the level camera's target.
struct CameraPath {
    glm::vec3 target{0.0f};   ///< orbit centre
    float radius = 1.0f;      ///< horizontal distance of the eye from the target
    float height = 0.0f;      ///< eye height above the target
    float start_angle = 0.0f; ///< angle of the level's own eye, radians
    float phase = 0.0f;       ///< seed-derived offset added to every frame's angle, radians
    std::uint32_t period = 1; ///< frames per full orbit (= --frames)
    bool from_level = true;   ///< false: the level had no camera; one was placed from bounds
    /// The walk: the eye after each fixed step of the walk script (empty: the orbit). Frame i
    /// shows step (i * size / period + offset) mod size.
    std::vector<scene::Transform> walk;
    std::uint32_t walk_offset = 0; ///< steps the seed moves frame 0 along the walk
    double walk_seconds = 0.0;     ///< simulated length of the walk
    std::string walk_file;         ///< the walk script
    bool still = false;            ///< --camera scene: the scene's camera, never moved
};

/// Facts about the device the capture ran on.
struct DeviceFacts {
    std::string name;
    std::string driver;
    std::string vulkan; ///< API version "1.3.x"
    bool cpu = false;   ///< a software rasteriser (lavapipe)
    bool timestamps = false;
};

/// Facts about the scene.
struct SceneFacts {
    std::string file;
    std::string name;
    std::uint64_t triangles = 0;
    std::size_t objects = 0; ///< renderable entities
};

/// Everything the run produced; the report writers read only this.
struct CaptureResult {
    Options options;
    std::string command_line;
    std::string date_utc; ///< ISO 8601, e.g. 2025-01-31T12:00:00Z
    DeviceFacts device;
    SceneFacts scene;
    CameraPath path;
    bool malloc_tuned = false;
    std::vector<std::string> styles;         ///< segment names ("plain", "plain+hull"), in order
    std::vector<std::string> passes;         ///< GPU passes reported (those that ran)
    std::vector<FrameRecord> frames;         ///< in measurement order
    std::vector<gpu::HostImage> screenshots; ///< per style: path frame SCREENSHOT_FRAME
    std::uint64_t pipelines_at_start = 0;    ///< Device::pipelines_created() after prepare()
    std::uint64_t pipelines_during = 0;      ///< created from then until the last frame
    std::uint32_t drain_frames = 0;          ///< unrecorded frames after each segment
    std::uint64_t frames_rendered = 0;       ///< every frame, warm-up and drain included
};

/// The camera path frame every screenshot shows.
inline constexpr std::uint32_t SCREENSHOT_FRAME = 0;

/// The style the ratios are relative to.
inline constexpr const char* BASELINE_STYLE = "plain";

} // namespace ink::capture
