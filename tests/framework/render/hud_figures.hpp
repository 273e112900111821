#pragma once
// Known HUD figures (every line present, GPU results available), for the HUD's text and GPU
// tests.

#include <ink/render/hud.hpp>

namespace ink::test {

/// Figures for a 240-frame window with GPU pass times and command counts of frame 1234/1235.
inline render::HudFigures known_hud_figures() {
    render::HudFigures f;
    f.device = "llvmpipe (LLVM 15.0.6, 256 bits)";
    f.styles = {"plain", "cel-hsl"};
    f.frames = 240;
    f.fps = 59.94;
    f.mean_ms = 16.683;
    f.p99_ms = 18.256;
    f.gpu_state = timing::GpuTimingState::Available;
    f.gpu_frame = 1234;
    f.gpu_latency = 2;
    f.passes = {{"scene", 1.2344, 1.2001}, {"composite", 0.25, 0.2449}, {"hud", 0.05, 0.051}};
    f.commands_frame = 1235;
    f.commands = {12, 3, 14, 123456};
    f.hud_commands = {1, 1, 1, 2000};
    return f;
}

} // namespace ink::test
