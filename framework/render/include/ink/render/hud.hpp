#pragma once
// Hud: the statistics overlay (FPS, frame time mean / p99, GPU ms per pass, command counts,
// device and style), drawn by the renderer's overlay hook in window and headless frames alike,
// with an application's own text panel (top right) and a crosshair when asked for.
// Dear ImGui lays the text out with its built-in font; the draw data goes through the neutral
// gpu layer (no ImGui backend). Figures: docs/timing.md ("HUD").

#include <ink/core/result.hpp>
#include <ink/gpu/command_list.hpp>
#include <ink/gpu/device.hpp>
#include <ink/render/renderer.hpp>
#include <ink/timing/gpu_pass_times.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

struct ImGuiContext;

namespace ink::render {

class FrameProfiler;

/// One GPU pass as the HUD shows it; NaN means "n/a".
struct HudPass {
    std::string name;
    double last_ms = std::numeric_limits<double>::quiet_NaN(); ///< in the newest timed frame
    double mean_ms = std::numeric_limits<double>::quiet_NaN(); ///< over the rolling window
};

/// Everything the HUD prints, gathered from a FrameProfiler (or made up by tests).
struct HudFigures {
    std::string device;              ///< GPU name
    std::vector<std::string> styles; ///< style names in use; empty: no style line
    std::size_t frames = 0;          ///< CPU frames in the rolling window (0: no figures yet)
    double fps = 0.0;                ///< window frames / window elapsed seconds
    double mean_ms = 0.0;            ///< window mean frame time
    double p99_ms = 0.0;             ///< window nearest-rank p99 frame time
    timing::GpuTimingState gpu_state = timing::GpuTimingState::Unsupported;
    std::optional<std::uint64_t> gpu_frame;      ///< the frame the GPU times belong to
    std::optional<std::uint64_t> gpu_latency;    ///< frames between it and the newest begun frame
    std::vector<HudPass> passes;                 ///< GpuPassTimes order
    std::optional<std::uint64_t> commands_frame; ///< the frame the counters belong to
    gpu::CommandStats commands;                  ///< that frame's counters, the HUD's included
    gpu::CommandStats hud_commands;              ///< the HUD's own share of them
};

/// Reads the figures from a profiler: CPU window, newest GPU frame, last recorded counters.
[[nodiscard]] HudFigures hud_figures(const FrameProfiler& profiler);

/// How a HUD line is coloured.
enum class HudLineKind : std::uint8_t { Heading, Normal, Unavailable, Selected };

/// One line of HUD text.
struct HudLine {
    std::string text;
    HudLineKind kind = HudLineKind::Normal;
};

/// The HUD text for a set of figures, one entry per line (monospace columns).
[[nodiscard]] std::vector<HudLine> hud_lines(const HudFigures& figures);

/// Looks of the HUD.
struct HudOptions {
    float font_scale = 1.5f;        ///< ImGui's 13 px font rasterised at 13 * font_scale px
    float background_alpha = 0.78f; ///< opacity of the dark panel
    float margin_px = 10.0f;        ///< panel offset from the top-left corner
};

/// A HUD panel's rectangle in output pixels.
struct HudRect {
    float x = 0.0f;
    float y = 0.0f;
    float width = 0.0f;
    float height = 0.0f;
};

/// The overlay. Create at load, prepare() every output format, then per frame update() and let
/// the renderer call record() through overlay(). Not thread-safe (one ImGui context each).
class Hud {
  public:
    /// Builds the font atlas and uploads it (load time: waits for the upload).
    static Result<std::unique_ptr<Hud>> create(gpu::Device& device, const HudOptions& options = {});
    Hud(const Hud&) = delete;
    Hud& operator=(const Hud&) = delete;
    ~Hud();

    /// Creates the pipeline for an output format now, so no frame compiles one.
    Result<void> prepare(gpu::Format output);
    /// Style names shown on the style line (empty: no line).
    void set_styles(std::vector<std::string> styles) { m_styles = std::move(styles); }
    /// Takes this frame's figures from the profiler (call after its begin_frame()).
    void update(const FrameProfiler& profiler);
    /// Shows these figures (tests, tools with figures of their own).
    void set_figures(const HudFigures& figures);

    /// Lays the text out and draws it into the open pass (the renderer's OverlayFn). Draws
    /// nothing while disabled.
    void record(gpu::CommandList& commands, gpu::Extent extent, gpu::Format format);
    /// An OverlayFn that calls record() on this HUD (which must outlive its use).
    [[nodiscard]] OverlayFn overlay();
    /// Flips `enabled`; bind it to a key, e.g. `if (input.was_pressed(Key::F1)) hud.toggle();`.
    void toggle() { enabled = !enabled; }
    /// An application's panel (e.g. a parameter editor), drawn at the top right while it has
    /// lines, whether or not the statistics are `enabled`; empty hides it.
    void set_panel(std::vector<HudLine> lines) { m_app_lines = std::move(lines); }

    /// Whether record() draws the statistics (toggle with toggle(), e.g. on F1).
    bool enabled = true;
    /// Whether record() draws a small cross at the centre of the output (what "the object
    /// under the crosshair" means).
    bool crosshair = false;

    /// The text shown now.
    [[nodiscard]] const std::vector<HudLine>& lines() const { return m_lines; }
    /// The statistics panel drawn by the last record() (empty before the first).
    [[nodiscard]] const HudRect& panel() const { return m_panel; }
    /// The application's panel drawn by the last record() (empty when it has no lines).
    [[nodiscard]] const HudRect& app_panel() const { return m_app_panel; }
    /// The HUD's own commands in the last record().
    [[nodiscard]] const gpu::CommandStats& own_commands() const { return m_own; }
    /// Output formats prepare() made a pipeline for.
    [[nodiscard]] std::size_t prepared_formats() const { return m_pipelines.size(); }

  private:
    struct FrameBuffers {
        gpu::BufferId vertices;
        gpu::BufferId indices;
        std::uint64_t vertex_bytes = 0;
        std::uint64_t index_bytes = 0;
    };
    Hud(gpu::Device& device, const HudOptions& options);
    Result<void> create_font();
    Result<gpu::PipelineId> pipeline(gpu::Format output);
    Result<void> ensure_capacity(FrameBuffers& frame, std::uint64_t vertex_bytes,
                                 std::uint64_t index_bytes);
    void layout(gpu::Extent extent);
    HudRect text_window(const char* id, const std::vector<HudLine>& lines, float x, float y,
                        bool right_aligned);
    void draw(gpu::CommandList& commands, gpu::Extent extent, gpu::PipelineId pipeline);

    gpu::Device& m_device;
    HudOptions m_options;
    ImGuiContext* m_context = nullptr;
    gpu::ImageId m_font;
    gpu::SamplerId m_sampler;
    gpu::DescriptorSetId m_font_set;
    std::vector<std::pair<gpu::Format, gpu::PipelineId>> m_pipelines;
    std::array<FrameBuffers, gpu::FRAMES_IN_FLIGHT> m_frames{};
    std::vector<std::string> m_styles;
    std::vector<HudLine> m_lines;
    std::vector<HudLine> m_app_lines;
    HudRect m_panel;
    HudRect m_app_panel;
    gpu::CommandStats m_own;
    bool m_warned_format = false;
};

} // namespace ink::render
