#pragma once
// The floor's `mesh` scene built in an App (bench_floor.cpp).

#include <ink/app/app.hpp>
#include <ink/scene/components.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace ink::bench {

/// A headless App at width x height drawing the floor's 6 spheres in `style`, each with
/// `outline` when one is given (the floor has none: for measuring the outline passes), prepared.
Result<std::unique_ptr<app::App>>
make_floor_app(std::uint32_t width, std::uint32_t height, const std::string& style = "plain",
               const std::optional<scene::Outline>& outline = std::nullopt);
/// One frame, waited for (what the floor times per frame).
Result<void> floor_frame(app::App& app);

} // namespace ink::bench
