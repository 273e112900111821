#version 450
#extension GL_GOOGLE_include_directive : require
// test-stripes: a style defined only under tests/ to prove the plugin API. Horizontal bands in
// object space, alternating the object's stripe colour and half of it, over y in [-1, 1].
// Inputs: surface.glsl varyings; the style data StripesStyle writes: style[0].rgb the colour.
// Specialisation constant 0 STRIPES: the band count (the style's key bits).
#include "frame.glsl"
#include "color.glsl"
#include "lighting.glsl"
#include "surface.glsl"

layout(constant_id = 0) const int STRIPES = 4;

void main() {
    // Undo the model matrix's translation and uniform scale: bands follow the object.
    vec3 centre = draw_object.object.model[3].xyz;
    float scale = length(draw_object.object.model[1].xyz);
    float y = (v_world_pos.y - centre.y) / scale;
    int band = int(floor(clamp((y + 1.0) * 0.5, 0.0, 0.9999) * float(STRIPES)));
    vec3 stripe = draw_object.object.style[0].rgb;
    vec3 color = (band % 2 == 0) ? stripe : 0.5 * stripe;
    o_color = vec4(color, 1.0);
    write_gbuffer();
}
