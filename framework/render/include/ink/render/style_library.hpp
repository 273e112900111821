#pragma once
// The style registry: applications register StylePrograms (a name and an id each); the library
// parses style JSON through them (the one parser for level files, glTF node extras and presets)
// and memoises key -> PipelineId on a Device.

#include <ink/core/json_reader.hpp>
#include <ink/gpu/device.hpp>
#include <ink/render/pipeline_key.hpp>
#include <ink/render/style_program.hpp>
#include <ink/scene/components.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ink::render {

/// Registered styles and the pipelines made for them.
class StyleLibrary {
  public:
    /// Most styles one library holds (StyleId is 8 bits).
    static constexpr std::size_t MAX_STYLES = 255;

    /// Registers a style and returns its id; the first one registered is the default style
    /// (scene::DEFAULT_STYLE: objects without a Style, the frozen fallback). A second style of
    /// the same name is an error.
    Result<scene::StyleId> add(std::unique_ptr<StyleProgram> program);
    /// The program of a style id, or nullptr.
    [[nodiscard]] const StyleProgram* find(scene::StyleId id) const;
    /// The id of the style with this name.
    [[nodiscard]] std::optional<scene::StyleId> id_named(std::string_view name) const;
    /// The name of a registered style ("" for an unknown id).
    [[nodiscard]] std::string_view name_of(scene::StyleId id) const;
    /// Names of all registered styles, in id order.
    [[nodiscard]] std::vector<std::string> names() const;
    /// "plain, cel-rgb, ..." for messages.
    [[nodiscard]] std::string name_list(std::string_view separator = ", ") const;
    [[nodiscard]] std::size_t size() const { return m_programs.size(); }

    /// The one style parser. Reads "preset" (a shipped preset's name, the starting values),
    /// `style_key` (a registered style's name) and that style's parameters over the preset's;
    /// without either key, `fallback` is the style (an error when it is nullopt).
    /// Unknown style names list the registered ones. Unread keys are left for the caller to
    /// warn about (JsonReader::warn_unread), since the object may hold keys of its own.
    Result<StyleValue> parse(JsonReader& in, std::string_view style_key = "style",
                             std::optional<scene::StyleId> fallback = scene::DEFAULT_STYLE) const;
    /// Parses parameters of `style` onto the entity's own parameter components, touching only
    /// the keys present (tools' `--shades` overrides).
    Result<void> parse_onto(JsonReader& in, scene::StyleId style, ecs::World& world,
                            ecs::Entity e) const;
    /// A style preset file: {"style": NAME, "name", "description", parameters...}.
    Result<StyleValue> load_preset(const std::filesystem::path& path,
                                   std::vector<std::string>* warnings = nullptr) const;
    /// The same from JSON text; `source` names it in messages.
    Result<StyleValue> parse_preset(std::string_view json_text, std::string_view source,
                                    std::vector<std::string>* warnings = nullptr) const;

    /// The pipeline for a key; created on first use. After freeze() nothing is compiled: a
    /// missing key logs once and returns the nearest prewarmed pipeline (the same style with
    /// its default bits, else the default style), so a frame never waits on a compile.
    Result<gpu::PipelineId> pipeline(gpu::Device& device, const PipelineKey& key);
    /// Creates pipelines for every key in `keys` and their fallbacks (scene load).
    Result<void> prewarm(gpu::Device& device, std::span<const PipelineKey> keys);
    /// From now on a missing pipeline is not compiled in the frame (see pipeline()).
    void freeze() { m_frozen = true; }
    /// Allows compiles again (before a new scene is prepared).
    void unfreeze() { m_frozen = false; }
    [[nodiscard]] bool frozen() const { return m_frozen; }
    /// Times pipeline() fell back on a frozen library.
    [[nodiscard]] std::uint64_t fallbacks() const { return m_fallbacks; }
    /// Scene target formats the pipelines are made for.
    void set_targets(const SceneTargets& targets) { m_targets = targets; }
    [[nodiscard]] const SceneTargets& targets() const { return m_targets; }

    /// The key drawn instead of `key` when it was not prewarmed: same style with its default
    /// bits.
    [[nodiscard]] PipelineKey near_fallback(PipelineKey key) const;
    /// The default style's key with the same pass, flags and targets.
    [[nodiscard]] PipelineKey default_fallback(PipelineKey key) const;
    /// The same key for any lights (LIGHTS_ANY): drawn when the frame's light layout changed
    /// since the prewarm. prewarm() always creates the default style's one.
    [[nodiscard]] static PipelineKey any_lights_fallback(PipelineKey key);

  private:
    std::vector<std::unique_ptr<StyleProgram>> m_programs;
    std::unordered_map<PipelineKey, gpu::PipelineId, PipelineKeyHash> m_pipelines;
    SceneTargets m_targets;
    bool m_frozen = false;
    bool m_warned = false;
    std::uint64_t m_fallbacks = 0;
};

/// Folder of the shipped style presets: asset_dir()/styles.
std::filesystem::path style_preset_dir();
/// Path of the preset called `name` (file stem) in `dir`.
std::filesystem::path style_preset_path(std::string_view name,
                                        const std::filesystem::path& dir = style_preset_dir());
/// Stems of the *.json presets in `dir`, sorted; empty when the folder does not exist.
std::vector<std::string> style_preset_names(const std::filesystem::path& dir = style_preset_dir());

} // namespace ink::render
