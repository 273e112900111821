#pragma once
// The sample level: a walled courtyard of about 36 m x 28 m (docs/game.md has its map).

#include "gltf_builder.hpp"

namespace ink::levelgen {

/// Builds the courtyard level: ground, walls, the arched gatehouse, the raised platform with its
/// stairs and ramp, the portico, the garden and its props, the lights and the spawn point.
GltfBuilder build_courtyard();

} // namespace ink::levelgen
