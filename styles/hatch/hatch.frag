#version 450
#extension GL_GOOGLE_include_directive : require
// hatch and combined: a Tonal Art Map (Praun et al. 2001) laid on the surface, its tone picked
// per pixel from the lightness of the paper's lit colour C_bright (tam.glsl). hatch multiplies
// the encoded base colour by the TAM value; combined multiplies the cel colour by it
// (C_out = C_TAM x C_cel, the paper's eq. 16) or hatches before the cel quantizer.
// Inputs: surface.glsl varyings, frame lights, ObjectData .emissive (w = 1: unlit), .model and
// .normal_matrix (object coordinates), the TAM array (set 0, binding 2) and the style data
// HatchStyle writes: style[0] = (hatch_scale, first TAM layer, ladder top T + 1, 0); combined
// adds the cel data from style[1] on (cel.glsl).
// Specialisation constants: 0 BLEND (0 two-tone, 1 table1, 2 six-way), 1 COORDS (0 uv,
// 1 object-space triplanar, 2 screen), 2 COMBINE (0 hatch, 1 cel then hatch, 2 hatch then cel),
// 3 CEL_MODE, 4 SHADES, 5 BANDS (as cel.frag's 0-2).
#include "frame.glsl"
#include "color.glsl"
#include "lighting.glsl"
#include "quantize.glsl"
#include "surface.glsl"
#include "tam.glsl"

layout(constant_id = 0) const int BLEND = 0;
layout(constant_id = 1) const int COORDS = 0;
layout(constant_id = 2) const int COMBINE = 0;
layout(constant_id = 3) const int CEL_MODE = 1;
layout(constant_id = 4) const int SHADES = 4;
layout(constant_id = 5) const int BANDS = 3;

#include "cel/cel.glsl"

const int COORDS_UV = 0;
const int COORDS_OBJECT = 1;
const int COORDS_SCREEN = 2;
const int COMBINE_NONE = 0;
const int COMBINE_CEL_THEN_HATCH = 1;

// The TAM value at this fragment: x the ladder position, h the object's hatch data. Gradients
// come from varyings times per-object factors (see tam_value).
float hatch_tone(float x, vec4 h) {
    float scale = h.x;
    float base = h.y;
    float top = h.z;
    if (COORDS == COORDS_UV) {
        return tam_value(BLEND, v_uv * scale, dFdx(v_uv) * scale, dFdy(v_uv) * scale, base, x,
                         top);
    }
    if (COORDS == COORDS_SCREEN) {
        // Fixed to the screen, not the surface ("shower door"): one tile per 256 px at scale 4.
        float k = scale * 0.25 / 256.0;
        return tam_value(BLEND, gl_FragCoord.xy * k, vec2(k, 0.0), vec2(0.0, k), base, x, top);
    }
    // Object-space triplanar. The inverse of the model's 3x3 is the transpose of the normal
    // matrix, so object position and normal come from the world ones without a varying.
    mat3 model = mat3(draw.model);
    vec3 origin = draw.model[3].xyz;
    mat3 to_object = transpose(mat3(draw_object.object.normal_matrix)) * (scale * 0.25);
    vec3 p = to_object * (v_world_pos.xyz - origin);
    vec3 dx = to_object * dFdx(v_world_pos.xyz);
    vec3 dy = to_object * dFdy(v_world_pos.xyz);
    vec3 a = abs(normalize(transpose(model) * v_world_normal));
    // Sharpened weights: a narrow blend zone around each plane's edge.
    vec3 w = a * a;
    w = w * w;
    w /= w.x + w.y + w.z;
    return w.x * tam_value(BLEND, p.zy, dx.zy, dy.zy, base, x, top) +
           w.y * tam_value(BLEND, p.xz, dx.xz, dy.xz, base, x, top) +
           w.z * tam_value(BLEND, p.xy, dx.xy, dy.xy, base, x, top);
}

void main() {
    vec4 base = surface_base_color();
    vec3 n = surface_normal();
    vec4 emissive = v_emissive;
    bool unlit = UNLIT;
    LightSum light = LightSum(vec3(0.0), vec3(0.0));
    float lightness = 1.0; // unlit materials are fully lit: paper white
    if (!unlit) {
        light = surface_light(n);
        lightness = tam_light_lightness(light.diffuse + light.specular);
    }
    vec4 h = draw_object.object.style[0];
    float tam = hatch_tone(tam_ladder(BLEND, lightness, h.z), h);
    vec3 color;
    if (COMBINE == COMBINE_NONE) {
        color = surface_base_encoded(base) * tam;
        // A select, not an if: see cel.glsl.
        bool glow = EMISSIVE && !unlit && any(greaterThan(emissive.rgb, vec3(0.0)));
        color = glow ? min(color + srgb_encode(emissive.rgb), vec3(1.0)) : color;
    } else if (COMBINE == COMBINE_CEL_THEN_HATCH) {
        color = cel_shade(base, emissive, light, 1) * tam; // eq. 16
    } else {
        color = cel_shade_scaled(base, emissive, light, tam, 1);
    }
    o_color = vec4(color, base.a);
    write_gbuffer();
}
