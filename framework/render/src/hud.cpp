#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/render/frame_profiler.hpp>
#include <ink/render/hud.hpp>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <span>

namespace ink::render {
namespace {

// The backend-free contract with ImGui: what the pipeline's Hud vertex layout and U16 indices
// expect (pos2 f32, uv2 f32, rgba8 = 20 bytes).
static_assert(sizeof(ImDrawVert) == 20, "gpu::VertexLayout::Hud is Dear ImGui's ImDrawVert");
static_assert(sizeof(ImDrawIdx) == 2, "the HUD draws with 16-bit indices");

constexpr float BASE_FONT_PX = 13.0f; // ProggyClean, ImGui's built-in font

// Makes a context current for a scope and restores the previous one, so an app's own ImGui
// context is left alone.
class ContextScope {
  public:
    explicit ContextScope(ImGuiContext* context) : m_previous(ImGui::GetCurrentContext()) {
        ImGui::SetCurrentContext(context);
    }
    ContextScope(const ContextScope&) = delete;
    ContextScope& operator=(const ContextScope&) = delete;
    ~ContextScope() { ImGui::SetCurrentContext(m_previous); }

  private:
    ImGuiContext* m_previous;
};

[[gnu::format(printf, 1, 2)]] std::string sformat(const char* fmt, ...) {
    char buffer[256];
    va_list args;
    va_start(args, fmt);
    const int n = std::vsnprintf(buffer, sizeof(buffer), fmt, args);
    va_end(args);
    return std::string(buffer, static_cast<std::size_t>(std::clamp(n, 0, 255)));
}

// "12.345" or "n/a" right-aligned in `width` columns.
std::string ms_or_na(double ms, int width, int decimals) {
    return std::isfinite(ms) ? sformat("%*.*f", width, decimals, ms) : sformat("%*s", width, "n/a");
}

ImVec4 color_of(HudLineKind kind) {
    switch (kind) {
    case HudLineKind::Heading:
        return {1.0f, 0.85f, 0.55f, 1.0f}; // warm ink on the dark panel
    case HudLineKind::Unavailable:
        return {0.62f, 0.62f, 0.62f, 1.0f};
    case HudLineKind::Selected:
        return {0.55f, 0.95f, 1.0f, 1.0f}; // the row an application's panel edits
    case HudLineKind::Normal:
        break;
    }
    return {0.94f, 0.94f, 0.94f, 1.0f};
}

// A text panel's size, from the text itself, so it is right in the first frame (an
// auto-resizing ImGui window is measured one frame and shown the next). Inside a frame.
ImVec2 text_size(const std::vector<HudLine>& lines) {
    const ImGuiStyle& style = ImGui::GetStyle();
    float width = 0.0f;
    for (const HudLine& line : lines) {
        const char* text = line.text.c_str();
        width = std::max(width, ImGui::CalcTextSize(text, text + line.text.size()).x);
    }
    const float n = static_cast<float>(lines.size());
    return {std::ceil(width + 2.0f * style.WindowPadding.x),
            std::ceil(n * ImGui::GetTextLineHeight() + (n - 1.0f) * style.ItemSpacing.y +
                      2.0f * style.WindowPadding.y)};
}

} // namespace

HudFigures hud_figures(const FrameProfiler& profiler) {
    HudFigures f;
    f.device = profiler.device_name();
    const timing::FrameSummary cpu = profiler.cpu_stats().window();
    f.frames = cpu.frames;
    f.fps = cpu.fps;
    f.mean_ms = cpu.mean_ms;
    f.p99_ms = cpu.p99_ms;
    const timing::GpuPassTimes& gpu = profiler.gpu();
    f.gpu_state = gpu.state();
    f.gpu_frame = gpu.last_frame();
    f.gpu_latency = gpu.latency_frames();
    for (const std::string& name : gpu.pass_names()) {
        HudPass p;
        p.name = name;
        p.last_ms = gpu.last_ms(name); // NaN while unavailable
        if (const auto window = gpu.pass(name)) {
            p.mean_ms = window->mean_ms;
        }
        f.passes.push_back(std::move(p));
    }
    f.commands_frame = profiler.last_commands_serial();
    f.commands = profiler.last_commands();
    return f;
}

std::vector<HudLine> hud_lines(const HudFigures& f) {
    using K = HudLineKind;
    std::vector<HudLine> lines;
    lines.push_back({f.device.empty() ? "unknown device" : f.device, K::Heading});
    if (!f.styles.empty()) {
        std::string joined;
        for (const std::string& s : f.styles) {
            joined += (joined.empty() ? "" : ", ") + s;
        }
        lines.push_back({"style  " + joined, K::Normal});
    }
    // FPS of zero elapsed time is undefined (FrameSummary holds 0): shown as n/a, like no frames.
    const bool cpu = f.frames > 0 && f.fps > 0.0;
    lines.push_back({cpu ? sformat("FPS    %7.1f  (%zu frames)", f.fps, f.frames)
                         : std::string("FPS        n/a"),
                     cpu ? K::Normal : K::Unavailable});
    lines.push_back({f.frames > 0 ? sformat("frame  mean %.2f ms  p99 %.2f ms", f.mean_ms, f.p99_ms)
                                  : std::string("frame  n/a"),
                     f.frames > 0 ? K::Normal : K::Unavailable});

    std::size_t name_width = 5; // "total"
    for (const HudPass& p : f.passes) {
        name_width = std::max(name_width, p.name.size());
    }
    const int nw = static_cast<int>(name_width);
    const bool gpu = f.gpu_state == timing::GpuTimingState::Available;
    if (gpu) {
        lines.push_back({sformat("%-*s %7s %7s  frame %llu (-%llu)", nw + 2, "GPU ms", "last",
                                 "mean", static_cast<unsigned long long>(f.gpu_frame.value_or(0)),
                                 static_cast<unsigned long long>(f.gpu_latency.value_or(0))),
                         K::Heading});
    } else {
        lines.push_back({f.gpu_state == timing::GpuTimingState::Pending
                             ? "GPU ms  n/a (waiting for frame N-2)"
                             : "GPU ms  n/a (no timestamps on this device)",
                         K::Unavailable});
    }
    double last_sum = 0.0;
    double mean_sum = 0.0;
    for (const HudPass& p : f.passes) {
        last_sum += p.last_ms; // NaN propagates: any n/a pass makes the total n/a
        mean_sum += p.mean_ms;
        const bool known = std::isfinite(p.last_ms);
        lines.push_back(
            {sformat("  %-*s %s %s", nw, p.name.c_str(), ms_or_na(p.last_ms, 7, 3).c_str(),
                     ms_or_na(p.mean_ms, 7, 3).c_str()),
             known ? K::Normal : K::Unavailable});
    }
    if (!f.passes.empty()) {
        lines.push_back({sformat("  %-*s %s %s", nw, "total", ms_or_na(last_sum, 7, 3).c_str(),
                                 ms_or_na(mean_sum, 7, 3).c_str()),
                         std::isfinite(last_sum) ? K::Normal : K::Unavailable});
    }

    if (f.commands_frame) {
        const gpu::CommandStats& c = f.commands;
        lines.push_back(
            {sformat("draws  %u (hud %u)  triangles %llu", c.draws, f.hud_commands.draws,
                     static_cast<unsigned long long>(c.triangles)),
             K::Normal});
        lines.push_back(
            {sformat("binds  pipeline %u  descriptor %u", c.pipeline_binds, c.descriptor_binds),
             K::Normal});
    } else {
        lines.push_back({"draws  n/a", K::Unavailable});
    }
    return lines;
}

Result<std::unique_ptr<Hud>> Hud::create(gpu::Device& device, const HudOptions& options) {
    INK_CHECK(options.font_scale >= 0.5f && options.font_scale <= 8.0f,
              "HudOptions::font_scale must be in [0.5, 8]");
    std::unique_ptr<Hud> hud(new Hud(device, options));
    INK_TRY(hud->create_font());
    return hud;
}

Hud::Hud(gpu::Device& device, const HudOptions& options) : m_device(device), m_options(options) {
    INK_CHECK(IMGUI_CHECKVERSION(), "Dear ImGui headers and library disagree");
    ImGuiContext* previous = ImGui::GetCurrentContext();
    m_context = ImGui::CreateContext();
    ImGui::SetCurrentContext(previous);
    ContextScope scope(m_context);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini: the HUD has no state worth saving
    io.LogFilename = nullptr;
    io.BackendRendererName = "inkwell";
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset; // draw_indexed takes vertex_offset
    ImGuiStyle& style = ImGui::GetStyle();
    ImGui::StyleColorsDark(&style);
    style.Colors[ImGuiCol_WindowBg] = {0.05f, 0.05f, 0.07f, 1.0f}; // alpha from the options
    style.WindowPadding = {8.0f, 6.0f};
    style.ItemSpacing = {8.0f, 1.0f};
    style.WindowRounding = 4.0f;
    style.WindowBorderSize = 0.0f;
    style.ScaleAllSizes(options.font_scale);
}

Hud::~Hud() {
    for (FrameBuffers& f : m_frames) {
        if (f.vertices.valid()) {
            m_device.destroy(f.vertices); // deferred: a frame in flight may still read them
        }
        if (f.indices.valid()) {
            m_device.destroy(f.indices);
        }
    }
    if (m_font_set.valid()) {
        m_device.destroy(m_font_set);
    }
    if (m_font.valid()) {
        m_device.destroy(m_font);
    }
    if (m_context != nullptr) {
        ImGui::DestroyContext(m_context);
    }
}

Result<void> Hud::create_font() {
    ContextScope scope(m_context);
    ImGuiIO& io = ImGui::GetIO();
    ImFontConfig config;
    // Rasterised at the display size rather than scaled up at draw time: crisp, not blurred.
    config.SizePixels = std::round(BASE_FONT_PX * m_options.font_scale);
    if (io.Fonts->AddFontDefault(&config) == nullptr) {
        return error(ErrorKind::Internal, "Dear ImGui could not add its default font");
    }
    unsigned char* pixels = nullptr;
    int width = 0;
    int height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    if (pixels == nullptr || width <= 0 || height <= 0) {
        return error(ErrorKind::Internal, "Dear ImGui could not build its font atlas");
    }
    auto image = m_device.create_image(
        {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height), 1, 1,
         gpu::Format::RGBA8Unorm, gpu::IMAGE_SAMPLED, "hud font atlas"});
    if (!image) {
        return image.error();
    }
    m_font = *image;
    const std::span<const unsigned char> texels(pixels,
                                                std::size_t(width) * std::size_t(height) * 4);
    INK_TRY(m_device.write_image(m_font, std::as_bytes(texels)));
    INK_TRY(m_device.flush_uploads());
    gpu::SamplerDesc sampler;
    sampler.mag = gpu::SamplerDesc::Filter::Linear;
    sampler.min = gpu::SamplerDesc::Filter::Linear;
    sampler.mip = gpu::SamplerDesc::Filter::Nearest;
    sampler.wrap_u = gpu::SamplerDesc::Wrap::ClampToEdge;
    sampler.wrap_v = gpu::SamplerDesc::Wrap::ClampToEdge;
    auto s = m_device.create_sampler(sampler);
    if (!s) {
        return s.error();
    }
    m_sampler = *s;
    // The atlas is the HUD's only texture: one persistent material set, bound once per frame.
    const gpu::SetWrite writes[] = {gpu::SetWrite::of_image(0, m_font, m_sampler)};
    auto set = m_device.create_set(gpu::SET_MATERIAL, writes);
    if (!set) {
        return set.error();
    }
    m_font_set = *set;
    return {};
}

Result<void> Hud::prepare(gpu::Format output) {
    auto p = pipeline(output);
    if (!p) {
        return p.error();
    }
    return {};
}

Result<gpu::PipelineId> Hud::pipeline(gpu::Format output) {
    for (const auto& [format, id] : m_pipelines) {
        if (format == output) {
            return id;
        }
    }
    gpu::PipelineDesc d;
    d.name = "hud";
    d.vertex_shader = "hud.vert.spv";
    d.fragment_shader = "hud.frag.spv";
    d.vertex_layout = gpu::VertexLayout::Hud;
    d.cull = gpu::CullMode::None; // ImGui emits both windings
    d.depth_test = false;
    d.depth_write = false;
    d.color_count = 1;
    d.color_formats[0] = output;
    d.blend[0] = gpu::BlendMode::Alpha;
    d.spec_constants = {{0, gpu::is_srgb(output) ? 1u : 0u}};
    auto id = m_device.create_pipeline(d);
    if (!id) {
        return id.error();
    }
    m_pipelines.emplace_back(output, *id);
    return *id;
}

void Hud::update(const FrameProfiler& profiler) {
    HudFigures figures = hud_figures(profiler);
    figures.hud_commands = m_own; // the HUD's share of the frame those counters belong to
    set_figures(figures);
}

void Hud::set_figures(const HudFigures& figures) {
    if (figures.styles.empty() && !m_styles.empty()) {
        HudFigures with_styles = figures;
        with_styles.styles = m_styles;
        m_lines = hud_lines(with_styles);
    } else {
        m_lines = hud_lines(figures);
    }
}

OverlayFn Hud::overlay() {
    return [this](gpu::CommandList& commands, gpu::Extent extent, gpu::Format format) {
        record(commands, extent, format);
    };
}

void Hud::record(gpu::CommandList& commands, gpu::Extent extent, gpu::Format format) {
    m_own = {};
    m_panel = {};
    m_app_panel = {};
    const bool stats = enabled && !m_lines.empty();
    if (extent.width == 0 || extent.height == 0 || (!stats && m_app_lines.empty() && !crosshair)) {
        return;
    }
    const bool prepared = std::any_of(m_pipelines.begin(), m_pipelines.end(),
                                      [&](const auto& entry) { return entry.first == format; });
    // A frame should never compile: say so once, then draw anyway.
    if (!prepared && !m_warned_format) {
        log::warn("render",
                  "HUD pipeline for output format {} created mid-frame; call "
                  "Hud::prepare() at load (reported once)",
                  gpu::format_name(format));
        m_warned_format = true;
    }
    auto p = pipeline(format);
    if (!p) {
        log::error("render", "HUD not drawn: {}", p.error().message);
        return;
    }
    ContextScope scope(m_context);
    layout(extent);
    const gpu::CommandStats before = commands.stats();
    draw(commands, extent, *p);
    m_own = commands.stats() - before;
}

void Hud::layout(gpu::Extent extent) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = {static_cast<float>(extent.width), static_cast<float>(extent.height)};
    io.DeltaTime = 1.0f / 60.0f; // nothing animates; ImGui only needs it positive
    ImGui::NewFrame();
    const float margin = m_options.margin_px;
    if (enabled && !m_lines.empty()) {
        m_panel = text_window("##inkwell-hud", m_lines, margin, margin, false);
    }
    if (!m_app_lines.empty()) {
        // Top right; below the statistics when the output is too narrow for both side by side.
        const float width = text_size(m_app_lines).x;
        const bool beside = m_panel.width == 0.0f ||
                            m_panel.x + m_panel.width + margin <= io.DisplaySize.x - margin - width;
        const float y = beside ? margin : m_panel.y + m_panel.height + margin;
        m_app_panel =
            text_window("##inkwell-app-panel", m_app_lines, io.DisplaySize.x - margin, y, true);
    }
    if (crosshair) {
        // Two dark-edged light strokes, legible on paper white and on ink.
        ImDrawList* draw = ImGui::GetForegroundDrawList();
        const ImVec2 c(std::floor(io.DisplaySize.x * 0.5f) + 0.5f,
                       std::floor(io.DisplaySize.y * 0.5f) + 0.5f);
        const float r = 6.0f * m_options.font_scale;
        for (const auto& [color, thickness] : {std::pair{IM_COL32(20, 20, 24, 220), 4.0f},
                                               std::pair{IM_COL32(250, 250, 250, 255), 2.0f}}) {
            draw->AddLine({c.x - r, c.y}, {c.x + r, c.y}, color, thickness);
            draw->AddLine({c.x, c.y - r}, {c.x, c.y + r}, color, thickness);
        }
    }
    ImGui::Render();
}

HudRect Hud::text_window(const char* id, const std::vector<HudLine>& lines, float x, float y,
                         bool right_aligned) {
    const ImVec2 size = text_size(lines);
    ImGui::SetNextWindowPos({right_aligned ? std::max(0.0f, x - size.x) : x, y}, ImGuiCond_Always);
    ImGui::SetNextWindowSize(size, ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(m_options.background_alpha);
    constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                       ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_NoFocusOnAppearing |
                                       ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
    HudRect rect;
    if (ImGui::Begin(id, nullptr, flags)) {
        for (const HudLine& line : lines) {
            ImGui::PushStyleColor(ImGuiCol_Text, color_of(line.kind));
            ImGui::TextUnformatted(line.text.c_str(), line.text.c_str() + line.text.size());
            ImGui::PopStyleColor();
        }
        const ImVec2 pos = ImGui::GetWindowPos();
        const ImVec2 actual = ImGui::GetWindowSize();
        rect = {pos.x, pos.y, actual.x, actual.y};
    }
    ImGui::End();
    return rect;
}

Result<void> Hud::ensure_capacity(FrameBuffers& frame, std::uint64_t vertex_bytes,
                                  std::uint64_t index_bytes) {
    // Grown by half again when too small; the old buffer goes through the deferred destroy.
    auto grow = [&](gpu::BufferId& buffer, std::uint64_t& capacity, std::uint64_t needed,
                    std::uint32_t usage, const char* name) -> Result<void> {
        if (capacity >= needed && buffer.valid()) {
            return {};
        }
        const std::uint64_t bytes = std::max<std::uint64_t>(needed + needed / 2, 16 * 1024);
        auto b = m_device.create_buffer({bytes, usage, gpu::MemoryUsage::Upload, name});
        if (!b) {
            return b.error();
        }
        if (buffer.valid()) {
            m_device.destroy(buffer);
        }
        buffer = *b;
        capacity = bytes;
        return {};
    };
    INK_TRY(
        grow(frame.vertices, frame.vertex_bytes, vertex_bytes, gpu::BUFFER_VERTEX, "hud vertices"));
    INK_TRY(grow(frame.indices, frame.index_bytes, index_bytes, gpu::BUFFER_INDEX, "hud indices"));
    return {};
}

void Hud::draw(gpu::CommandList& commands, gpu::Extent extent, gpu::PipelineId pipeline) {
    const ImDrawData* data = ImGui::GetDrawData();
    if (data == nullptr || !data->Valid || data->TotalVtxCount == 0) {
        return;
    }
    // One buffer pair per frame slot: the slot's previous frame (N-2) has finished with it.
    FrameBuffers& frame = m_frames[m_device.frame_slot()];
    const std::uint64_t vertex_bytes = std::uint64_t(data->TotalVtxCount) * sizeof(ImDrawVert);
    const std::uint64_t index_bytes = std::uint64_t(data->TotalIdxCount) * sizeof(ImDrawIdx);
    if (auto r = ensure_capacity(frame, vertex_bytes, index_bytes); !r) {
        log::error("render", "HUD not drawn: {}", r.error().message);
        return;
    }
    auto* vertices = static_cast<ImDrawVert*>(m_device.mapped(frame.vertices));
    auto* indices = static_cast<ImDrawIdx*>(m_device.mapped(frame.indices));
    for (int i = 0; i < data->CmdListsCount; ++i) {
        const ImDrawList* list = data->CmdLists[i];
        std::memcpy(vertices, list->VtxBuffer.Data, list->VtxBuffer.Size * sizeof(ImDrawVert));
        std::memcpy(indices, list->IdxBuffer.Data, list->IdxBuffer.Size * sizeof(ImDrawIdx));
        vertices += list->VtxBuffer.Size;
        indices += list->IdxBuffer.Size;
    }

    commands.bind_pipeline(pipeline);
    commands.bind_set(gpu::SET_MATERIAL, m_font_set);
    commands.bind_vertex_buffer(frame.vertices);
    commands.bind_index_buffer(frame.indices, gpu::IndexType::U16);
    // ImGui's pixels (origin DisplayPos) to clip space: x' = x * 2 / w - 1 - 2 * pos / w.
    const float scale[2] = {2.0f / data->DisplaySize.x, 2.0f / data->DisplaySize.y};
    const float transform[4] = {scale[0], scale[1], -1.0f - data->DisplayPos.x * scale[0],
                                -1.0f - data->DisplayPos.y * scale[1]};
    commands.push_constants(transform, sizeof(transform));

    const ImVec2 origin = data->DisplayPos;
    const ImVec2 fb_scale = data->FramebufferScale;
    const float max_x = static_cast<float>(extent.width);
    const float max_y = static_cast<float>(extent.height);
    std::uint32_t first_index = 0;
    std::int32_t first_vertex = 0;
    for (int i = 0; i < data->CmdListsCount; ++i) {
        const ImDrawList* list = data->CmdLists[i];
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback != nullptr) {
                continue; // the HUD adds no callbacks
            }
            const float x0 = std::max((cmd.ClipRect.x - origin.x) * fb_scale.x, 0.0f);
            const float y0 = std::max((cmd.ClipRect.y - origin.y) * fb_scale.y, 0.0f);
            const float x1 = std::min((cmd.ClipRect.z - origin.x) * fb_scale.x, max_x);
            const float y1 = std::min((cmd.ClipRect.w - origin.y) * fb_scale.y, max_y);
            if (x1 <= x0 || y1 <= y0) {
                continue;
            }
            commands.set_scissor(static_cast<std::int32_t>(x0), static_cast<std::int32_t>(y0),
                                 static_cast<std::uint32_t>(x1 - x0),
                                 static_cast<std::uint32_t>(y1 - y0));
            commands.draw_indexed(cmd.ElemCount, 1, first_index + cmd.IdxOffset,
                                  first_vertex + static_cast<std::int32_t>(cmd.VtxOffset), 0);
        }
        first_index += static_cast<std::uint32_t>(list->IdxBuffer.Size);
        first_vertex += list->VtxBuffer.Size;
    }
    commands.set_scissor(0, 0, extent.width, extent.height); // leave the pass as it was found
}

} // namespace ink::render
