#version 450
#extension GL_GOOGLE_include_directive : require
// HUD fragment shader: vertex colour times the font atlas (set 1 binding 0, RGBA8, white glyphs
// with coverage in alpha), blended over the output with straight alpha.
// Specialisation constant 0 OUTPUT_SRGB: 1 when the output format is sRGB. ImGui's colours and
// alphas are meant for blending encoded values; an sRGB target blends in linear light, which
// would wash the translucent panel out. So the colour is decoded (the hardware's encode on write
// restores it) and alpha becomes 1 - (1 - a)^2: what lets through, (1 - a), is squared like the
// light behind it, so a dark panel looks about as dark as on a UNORM target (within 4/255 over
// white; a 2.2 power would be about 10/255 too dark).
#include "color.glsl"
layout(constant_id = 0) const uint OUTPUT_SRGB = 0;
layout(set = 1, binding = 0) uniform sampler2D u_font;
layout(location = 0) in vec2 v_uv;
layout(location = 1) in vec4 v_color;
layout(location = 0) out vec4 o_color;
void main() {
    vec4 c = v_color * texture(u_font, v_uv);
    if (OUTPUT_SRGB == 1u) {
        c = vec4(srgb_decode(c.rgb), 1.0 - (1.0 - c.a) * (1.0 - c.a));
    }
    o_color = c;
}
