// contact-sheet.png: every style's screenshot side by side, labelled.
#include "report_data.hpp"

#include <ink/tools/text.hpp>

#include <algorithm>

namespace ink::capture {
namespace {

constexpr std::size_t MAX_COLUMNS = 4;
constexpr std::uint32_t MAX_CELL_WIDTH = 640; // larger screenshots are box-filtered down
constexpr tools::Rgb8 BACKGROUND{0xf4, 0xf1, 0xea};
constexpr tools::Rgb8 INK{0x22, 0x22, 0x2a};

// Box filter by an integer factor (keeps the sheet a sensible size at 1280x720 and above).
gpu::HostImage shrink(const gpu::HostImage& src, std::uint32_t factor) {
    if (factor <= 1) {
        return src;
    }
    gpu::HostImage dst;
    dst.width = std::max<std::uint32_t>(src.width / factor, 1);
    dst.height = std::max<std::uint32_t>(src.height / factor, 1);
    dst.format = src.format;
    dst.bytes.resize(std::size_t{dst.width} * dst.height * 4);
    for (std::uint32_t y = 0; y < dst.height; ++y) {
        for (std::uint32_t x = 0; x < dst.width; ++x) {
            std::uint32_t sum[4] = {0, 0, 0, 0};
            for (std::uint32_t dy = 0; dy < factor; ++dy) {
                for (std::uint32_t dx = 0; dx < factor; ++dx) {
                    const std::size_t i =
                        (std::size_t{y * factor + dy} * src.width + x * factor + dx) * 4;
                    for (int c = 0; c < 4; ++c) {
                        sum[c] += src.bytes[i + static_cast<std::size_t>(c)];
                    }
                }
            }
            for (int c = 0; c < 4; ++c) {
                dst.bytes[(std::size_t{y} * dst.width + x) * 4 + static_cast<std::size_t>(c)] =
                    static_cast<std::uint8_t>((sum[c] + factor * factor / 2) / (factor * factor));
            }
        }
    }
    return dst;
}

void fill(gpu::HostImage& img, tools::Rgb8 c) {
    for (std::size_t i = 0; i + 3 < img.bytes.size(); i += 4) {
        img.bytes[i] = c[0];
        img.bytes[i + 1] = c[1];
        img.bytes[i + 2] = c[2];
        img.bytes[i + 3] = 255;
    }
}

void blit(gpu::HostImage& dst, const gpu::HostImage& src, std::uint32_t x0, std::uint32_t y0) {
    const bool swap = src.format == gpu::Format::BGRA8Unorm || src.format == gpu::Format::BGRA8Srgb;
    for (std::uint32_t y = 0; y < src.height && y0 + y < dst.height; ++y) {
        for (std::uint32_t x = 0; x < src.width && x0 + x < dst.width; ++x) {
            const std::uint8_t* s = &src.bytes[(std::size_t{y} * src.width + x) * 4];
            std::uint8_t* d = &dst.bytes[(std::size_t{y0 + y} * dst.width + x0 + x) * 4];
            d[0] = swap ? s[2] : s[0];
            d[1] = s[1];
            d[2] = swap ? s[0] : s[2];
            d[3] = 255;
        }
    }
}

} // namespace

gpu::HostImage contact_sheet(const std::vector<gpu::HostImage>& shots,
                             const std::vector<std::string>& names) {
    std::uint32_t shot_w = 1;
    std::uint32_t shot_h = 1;
    for (const gpu::HostImage& s : shots) {
        shot_w = std::max(shot_w, s.width);
        shot_h = std::max(shot_h, s.height);
    }
    const std::uint32_t factor = (shot_w + MAX_CELL_WIDTH - 1) / MAX_CELL_WIDTH;
    const std::uint32_t cell_w = std::max<std::uint32_t>(shot_w / std::max(factor, 1u), 1);
    const std::uint32_t cell_h = std::max<std::uint32_t>(shot_h / std::max(factor, 1u), 1);
    // Labels: the 13 px font at 2x from 320 px cells up, 1x below (160x90 test captures).
    const int scale = cell_w >= 320 ? 2 : 1;
    const std::uint32_t pad = cell_w >= 320 ? 16 : 6;
    const auto label_h = static_cast<std::uint32_t>(tools::text_height(scale)) + pad;
    const std::size_t columns = std::clamp<std::size_t>(shots.size(), 1, MAX_COLUMNS);
    const std::size_t rows = std::max<std::size_t>((shots.size() + columns - 1) / columns, 1);

    gpu::HostImage sheet;
    sheet.format = gpu::Format::RGBA8Unorm;
    sheet.width = static_cast<std::uint32_t>(columns) * (cell_w + pad) + pad;
    sheet.height = static_cast<std::uint32_t>(rows) * (cell_h + label_h + pad) + pad;
    sheet.bytes.resize(std::size_t{sheet.width} * sheet.height * 4);
    fill(sheet, BACKGROUND);
    for (std::size_t i = 0; i < shots.size(); ++i) {
        const auto col = static_cast<std::uint32_t>(i % columns);
        const auto row = static_cast<std::uint32_t>(i / columns);
        const std::uint32_t x = pad + col * (cell_w + pad);
        const std::uint32_t y = pad + row * (cell_h + label_h + pad);
        if (!shots[i].bytes.empty()) {
            blit(sheet, shrink(shots[i], factor), x, y);
        }
        const std::string& label = i < names.size() ? names[i] : std::string("?");
        const int tw = tools::text_width(label, scale);
        const int tx = static_cast<int>(x) + std::max(0, (static_cast<int>(cell_w) - tw) / 2);
        tools::draw_text(sheet, tx, static_cast<int>(y + cell_h + pad / 2), label, INK, scale);
    }
    return sheet;
}

} // namespace ink::capture
