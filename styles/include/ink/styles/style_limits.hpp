#pragma once
// Ranges of the scene::Style parameters the built-in styles accept; the values live next to
// the Style component (ink/scene/components.hpp).

#include <ink/scene/components.hpp>

namespace ink::styles {

using scene::DEFAULT_BANDS;
using scene::DEFAULT_SHADES;
using scene::MAX_SHADES;

} // namespace ink::styles
