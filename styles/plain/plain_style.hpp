#pragma once
// plain: per-pixel lit base colour; the baseline every other style is measured against.

#include <ink/render/style_program.hpp>

namespace ink::styles {

/// The plain lit style (mesh.vert + plain.frag): no parameters, no key bits.
class PlainStyle final : public render::StyleProgram {
  public:
    [[nodiscard]] std::string_view name() const override { return "plain"; }
    [[nodiscard]] gpu::PipelineDesc specialize(const render::PipelineKey& key,
                                               const render::SceneTargets& targets) const override;
};

} // namespace ink::styles
