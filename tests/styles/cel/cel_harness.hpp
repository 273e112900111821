#pragma once
// Shared set-up of the style GPU tests (cel, hatch): a validated device (GpuTest), the built-in
// styles, a Renderer, one-frame rendering with read-back of the scene targets, and image
// helpers.

#include <ink/gpu/readback.hpp>
#include <ink/render/renderer.hpp>
#include <ink/scene/components.hpp>
#include <ink/styles/cel_params.hpp>
#include <ink/test/gpu_fixture.hpp>

#include <glm/glm.hpp>

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace ink::test {

/// The scene targets of one rendered frame.
struct SceneFrame {
    gpu::HostImage color;    ///< RGBA8 (or RGBA16F), display-referred
    gpu::HostImage geometry; ///< view normal, view depth, id (render::GeometryTexel)
    /// An RGBA8 colour pixel.
    [[nodiscard]] glm::u8vec4 rgba(std::uint32_t x, std::uint32_t y) const;
    /// A colour pixel of either format as floats.
    [[nodiscard]] glm::vec4 color_at(std::uint32_t x, std::uint32_t y) const;
    /// The ObjectData index + 1 drawn at a pixel (0: background).
    [[nodiscard]] std::uint32_t object(std::uint32_t x, std::uint32_t y) const;
    [[nodiscard]] glm::vec3 view_normal(std::uint32_t x, std::uint32_t y) const;
};

/// A registered style by name with the cel parameters an object carries.
struct CelLook {
    std::string style = "plain";
    styles::CelParams params;
};

/// GPU fixture with styles and a renderer.
class CelRenderTest : public GpuTest {
  protected:
    /// Format of the scene colour target (RGBA8, as shipped, unless a test needs more bits).
    [[nodiscard]] virtual gpu::Format color_format() const { return gpu::Format::RGBA8Unorm; }
    void SetUp() override;
    void TearDown() override;

    /// Records, submits and reads back one frame of `draws` with every scene target written
    /// (pipelines are prewarmed first).
    SceneFrame render(const render::DrawList& draws, const render::RenderView& view,
                      std::span<const render::GpuLight> lights, gpu::Extent extent);
    /// A draw of `mesh` with `material`: its key bits and style data from the style's own
    /// program (an entity carrying `look.params`), its colour `base_color`.
    void add_draw(render::DrawList& draws, const CelLook& look, MeshHandle mesh,
                  MaterialHandle material, std::uint32_t object_id, glm::vec4 base_color,
                  const glm::mat4& model = glm::mat4(1.0f), std::uint32_t flags = 0,
                  std::uint8_t key_flags = 0);
    /// The same for any registered style: `params` gives the entity the style's program reads
    /// (key bits, style data) its parameter components.
    void add_styled_draw(render::DrawList& draws, const std::string& style,
                         const std::function<void(ecs::World&, ecs::Entity)>& params,
                         MeshHandle mesh, MaterialHandle material, std::uint32_t object_id,
                         glm::vec4 base_color, const glm::mat4& model = glm::mat4(1.0f),
                         std::uint32_t flags = 0, std::uint8_t key_flags = 0);

    render::StyleLibrary m_styles;
    std::unique_ptr<render::Renderer> m_renderer;
};

/// A directional light giving every surface exactly `ambient` of diffuse light and nothing else
/// (L_diff = L_spec = 0), so the lit colour is base * ambient.
render::GpuLight ambient_only_light(float ambient);

/// Writes `image` (RGBA8) as $INK_TEST_IMAGES/<name>.png when that variable is set.
void save_test_image(const gpu::HostImage& image, const std::string& name);

/// Hue in degrees [0, 360) and chroma (max - min) of a colour.
struct HueChroma {
    float hue = 0.0f;
    float chroma = 0.0f;
};
HueChroma hue_chroma(glm::vec3 c);

/// An RGBA16F image as RGBA8 (for saving).
gpu::HostImage to_rgba8(const gpu::HostImage& image);

} // namespace ink::test
