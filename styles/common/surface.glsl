// What every scene-pass fragment shader shares: mesh.vert's varyings (varyings.glsl), the
// surface base colour and the lit colour. Needs frame.glsl, color.glsl and lighting.glsl.
// Fragment shaders read their draw's values from the flat varyings, not from the push
// constants (draw.glsl), which lavapipe gathers per pixel.
#ifndef INK_SURFACE_GLSL
#define INK_SURFACE_GLSL

#include "draw.glsl"
#define INK_VARYING in
#include "varyings.glsl"

layout(location = 0) out vec4 o_color;   // display-referred (sRGB-encoded) colour
layout(location = 1) out uvec2 o_geometry; // view normal, view depth, id (frame.glsl)

// Specialisation constant 10: alpha-tested material (glTF alphaMode MASK): fragments whose
// alpha is below the cutoff are discarded. A pipeline variant, so opaque objects keep their
// early depth test.
layout(constant_id = 10) const bool ALPHA_MASK = false;
// Specialisation constants 11 and 12: the frame's passes read the normal / object id, so the
// pipeline has the geometry target and this shader writes it (both are set together).
// Otherwise nothing of it is computed.
layout(constant_id = 11) const bool WRITE_NORMAL = false;
layout(constant_id = 12) const bool WRITE_ID = false;
// Specialisation constant 13: the object's material has a texture and its mesh UVs (the key's
// KEY_TEXTURED). llvmpipe runs both sides of a branch, so untextured pipelines have no sampling.
layout(constant_id = 13) const bool TEXTURED = false;
// Specialisation constant 17: KHR_materials_unlit (the key's KEY_UNLIT): the base colour as is.
layout(constant_id = 17) const bool UNLIT = false;
// Specialisation constant 18: the material emits (the key's KEY_EMISSIVE). Styles that add a glow
// (cel-bands, hatch) compute it only then: both sides of a select cost every pixel on lavapipe.
layout(constant_id = 18) const bool EMISSIVE = false;

// Base colour in linear RGBA: material factor times texture (alpha-tested when ALPHA_MASK); its
// rgb encoded when BASE_ENCODED (read it with surface_base_encoded()).
vec4 surface_base_color() {
    vec4 c = v_base_color;
    if (TEXTURED) {
        vec4 t = draw.uv_transform;
        vec2 uv = v_uv * t.zw + t.xy;
        c *= texture(u_base_color, uv);
    }
    if (ALPHA_MASK && c.a < draw.alpha_cutoff) {
        discard;
    }
    if (STYLE_IN_ALPHA) {
        c.a = 1.0; // opaque (glTF: alpha ignored); v_base_color.a is the style's
    }
    return c;
}

// The base colour (surface_base_color()) sRGB-encoded: as mesh.vert passed it when BASE_ENCODED.
vec3 surface_base_encoded(vec4 base) {
    return BASE_ENCODED ? base.rgb : srgb_encode(base.rgb);
}

// Writes the geometry target when the frame has it (every style calls it): the surface's
// interpolated normal facing the camera, its view depth and its id (v_draw.x: ObjectData index
// + 1 and the object's tag, frame.glsl; 0 is the background).
void write_gbuffer() {
    if (WRITE_NORMAL || WRITE_ID) {
        vec3 n = normalize(mat3(frame.view) * normalize(v_world_normal));
        o_geometry = ink_geometry(gl_FrontFacing ? n : -n, v_world_pos.w, v_draw.x);
    }
}

// Front-facing world normal.
vec3 surface_normal() {
    vec3 n = normalize(v_world_normal);
    return gl_FrontFacing ? n : -n;
}

// The paper's lighting at this fragment, seen from the camera.
LightSum surface_light(vec3 n) {
    vec3 view_dir = normalize(frame.camera_pos.xyz - v_world_pos.xyz);
    return gather_light(v_world_pos.xyz, n, view_dir, int(v_draw.y));
}

// Lit colour in linear RGB: base * (diffuse + specular) + emissive. Unlit materials
// (UNLIT, KHR_materials_unlit) keep their base colour.
vec3 surface_lit_color(vec3 base, vec3 n, vec4 emissive) {
    if (UNLIT) {
        return base;
    }
    LightSum light = surface_light(n);
    return base * (light.diffuse + light.specular) + emissive.rgb;
}

#endif
