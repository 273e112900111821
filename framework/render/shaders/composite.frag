#version 450
#extension GL_GOOGLE_include_directive : require
// Composite: copies the display-referred scene colour (set 2 binding 0) into the output.
// Specialisation constant 0 OUTPUT_SRGB: 1 when the output format is an sRGB format (the
// hardware encodes on write, so the already-encoded colour is decoded first).
#include "color.glsl"
layout(constant_id = 0) const uint OUTPUT_SRGB = 0;
layout(set = 2, binding = 0) uniform sampler2D u_scene;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;
void main() {
    vec4 c = texelFetch(u_scene, ivec2(gl_FragCoord.xy), 0);
    // Opaque output: screenshots and windows show the composited frame, not its coverage.
    o_color = vec4(OUTPUT_SRGB == 1u ? srgb_decode(c.rgb) : c.rgb, 1.0);
}
