#include <ink/core/check.hpp>
#include <ink/tools/text.hpp>

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace ink::tools {
namespace {

// The atlas is built once per process; ImFontAtlas needs no ImGui context.
struct FontAtlas {
    ImFontAtlas atlas;
    ImFont* font = nullptr;
    unsigned char* pixels = nullptr;
    int width = 0;
    int height = 0;

    FontAtlas() {
        font = atlas.AddFontDefault();
        atlas.GetTexDataAsAlpha8(&pixels, &width, &height);
    }
};

const FontAtlas& font_atlas() {
    static const FontAtlas atlas;
    return atlas;
}

const ImFontGlyph* glyph_of(const FontAtlas& f, char c) {
    const auto code = static_cast<unsigned char>(c);
    const ImWchar w = code >= 32 && code < 127 ? static_cast<ImWchar>(code) : ImWchar('?');
    return f.font->FindGlyph(w);
}

} // namespace

int text_width(std::string_view text, int scale) {
    const FontAtlas& f = font_atlas();
    float advance = 0.0f;
    for (char c : text) {
        if (const ImFontGlyph* g = glyph_of(f, c)) {
            advance += g->AdvanceX;
        }
    }
    return static_cast<int>(std::ceil(advance)) * std::max(scale, 1);
}

int text_height(int scale) {
    return static_cast<int>(std::ceil(font_atlas().font->FontSize)) * std::max(scale, 1);
}

void draw_text(gpu::HostImage& image, int x, int y, std::string_view text, Rgb8 color, int scale) {
    INK_CHECK(gpu::format_bytes(image.format) == 4 && image.format != gpu::Format::R32Uint &&
                  image.format != gpu::Format::D32Float,
              "draw_text: only 8-bit RGBA/BGRA images");
    const bool bgra =
        image.format == gpu::Format::BGRA8Unorm || image.format == gpu::Format::BGRA8Srgb;
    const Rgb8 c = bgra ? Rgb8{color[2], color[1], color[0]} : color;
    scale = std::max(scale, 1);
    const FontAtlas& f = font_atlas();
    float pen = 0.0f; // in unscaled font pixels
    for (char ch : text) {
        const ImFontGlyph* g = glyph_of(f, ch);
        if (g == nullptr) {
            continue;
        }
        if (g->Visible != 0) {
            // The default font is pixel-snapped: glyph corners are whole pixels.
            const int gx = static_cast<int>(std::lround(pen + g->X0));
            const int gy = static_cast<int>(std::lround(g->Y0));
            const int u0 = static_cast<int>(std::lround(g->U0 * static_cast<float>(f.width)));
            const int v0 = static_cast<int>(std::lround(g->V0 * static_cast<float>(f.height)));
            const int gw =
                static_cast<int>(std::lround((g->U1 - g->U0) * static_cast<float>(f.width)));
            const int gh =
                static_cast<int>(std::lround((g->V1 - g->V0) * static_cast<float>(f.height)));
            for (int py = 0; py < gh * scale; ++py) {
                const int iy = y + gy * scale + py;
                if (iy < 0 || iy >= static_cast<int>(image.height)) {
                    continue;
                }
                for (int px = 0; px < gw * scale; ++px) {
                    const int ix = x + gx * scale + px;
                    if (ix < 0 || ix >= static_cast<int>(image.width)) {
                        continue;
                    }
                    const unsigned a =
                        f.pixels[static_cast<std::size_t>(v0 + py / scale) * f.width + u0 +
                                 px / scale];
                    if (a == 0) {
                        continue;
                    }
                    std::uint8_t* p =
                        &image.bytes[(static_cast<std::size_t>(iy) * image.width + ix) * 4];
                    for (int k = 0; k < 3; ++k) {
                        p[k] =
                            static_cast<std::uint8_t>((c[k] * a + p[k] * (255u - a) + 127u) / 255u);
                    }
                    p[3] = static_cast<std::uint8_t>(std::max<unsigned>(p[3], a));
                }
            }
        }
        pen += g->AdvanceX;
    }
}

} // namespace ink::tools
