// Inputs every scene-pass fragment shader shares (from mesh.vert), the surface base colour and
// the lit colour. Needs frame.glsl, color.glsl and lighting.glsl.
#ifndef INK_SURFACE_GLSL
#define INK_SURFACE_GLSL

#include "draw.glsl"
#include "forward.glsl"

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec3 v_world_normal;
layout(location = 3) in vec2 v_uv;
// The object's index into objects[] (forward.glsl): a read of objects[v_object] gathers per
// pixel, so styles read their first style vec4s with f_style(i) instead.
#define v_object (f_ids.y)

layout(location = 0) out vec4 o_color;   // display-referred (sRGB-encoded) colour
layout(location = 1) out vec4 o_normal;  // view-space normal xyz, w = view depth
layout(location = 2) out uint o_id;      // ObjectData index + 1 (0 = background)

// Specialisation constant 10: alpha-tested material (glTF alphaMode MASK): fragments whose
// alpha is below the cutoff are discarded. A pipeline variant, so opaque objects keep their
// early depth test.
layout(constant_id = 10) const bool ALPHA_MASK = false;
// Specialisation constants 11 and 12: the frame's passes read the normal / object-id target, so
// the pipeline has it and this shader writes it. Otherwise neither is computed.
layout(constant_id = 11) const bool WRITE_NORMAL = false;
layout(constant_id = 12) const bool WRITE_ID = false;
// Specialisation constant 13: the object's material has a texture and its mesh UVs (the key's
// KEY_TEXTURED). llvmpipe runs both sides of a branch, so untextured pipelines have no sampling.
layout(constant_id = 13) const bool TEXTURED = false;
// Specialisation constant 17: KHR_materials_unlit (the key's KEY_UNLIT): the base colour as is.
layout(constant_id = 17) const bool UNLIT = false;

// Base colour in linear RGBA: material factor times texture (alpha-tested when ALPHA_MASK).
vec4 surface_base_color() {
    vec4 c = f_base_color;
    if (TEXTURED) {
        vec4 t = draw.uv_transform;
        vec2 uv = v_uv * t.zw + t.xy;
        c *= texture(u_base_color, uv);
    }
    if (ALPHA_MASK && c.a < f_emissive.w) {
        discard;
    }
    return c;
}

// srgb_encode(base.rgb) of surface_base_color(): from mesh_style_srgb.vert unless textured.
// (A shader that never reads them defines INK_NO_SRGB_INPUTS: see INK_STYLE_INPUTS.)
vec3 surface_base_srgb(vec4 base) {
#ifdef INK_NO_SRGB_INPUTS
    return srgb_encode(base.rgb);
#else
    return FORWARD_SRGB && !TEXTURED ? f_base_srgb.rgb : srgb_encode(base.rgb);
#endif
}

// srgb_encode(emissive.rgb) of the draw's emissive colour.
vec3 surface_emissive_srgb(vec4 emissive) {
#ifdef INK_NO_SRGB_INPUTS
    return srgb_encode(emissive.rgb);
#else
    return FORWARD_SRGB ? f_emissive_srgb.rgb : srgb_encode(emissive.rgb);
#endif
}

// Writes the normal and id targets when the frame has them (every style calls it).
void write_gbuffer(vec3 n) {
    if (WRITE_NORMAL) {
        // From the frame's uniforms: a flat varying would cost every pipeline its setup, this
        // read only the pipelines that write the normal target.
        vec4 view_pos = frame.view * vec4(v_world_pos, 1.0);
        o_normal = vec4(normalize(mat3(frame.view) * n), -view_pos.z);
    }
    if (WRITE_ID) {
        o_id = v_object + 1u; // the frame's object (ObjectData index) + 1; 0 = background
    }
}

// Front-facing world normal.
vec3 surface_normal() {
    vec3 n = normalize(v_world_normal);
    return gl_FrontFacing ? n : -n;
}

// The paper's lighting at this fragment, seen from the camera.
LightSum surface_light(vec3 n) {
    vec3 camera = forward_lights() ? f_light0.xyz : frame.camera_pos.xyz;
    vec3 view_dir = normalize(camera - v_world_pos);
    return gather_light(v_world_pos, n, view_dir, int(f_ids.x));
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
