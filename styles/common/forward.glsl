// Per-draw values a scene-pass fragment shader reads, forwarded by the vertex shader (mesh.vert)
// as flat varyings. Mesa 22.3's llvmpipe reads a uniform, push-constant or storage buffer in a
// fragment shader with one masked gather per lane and component (it cannot prove the first lane
// active); in a vertex shader the same read is one scalar load, and a flat input is one load per
// block of pixels. On the floor's spheres a read of draw.base_color in the fragment shader cost
// three times as much as the flat input (docs/perf.md). mesh.vert defines INK_FORWARD_OUT before
// including this file; fragment shaders get the inputs through surface.glsl and lighting.glsl.
// Needs frame.glsl, draw.glsl and color.glsl.
#ifndef INK_FORWARD_GLSL
#define INK_FORWARD_GLSL

#ifdef INK_FORWARD_OUT
#define INK_FLAT flat out
#else
#define INK_FLAT flat in
#endif

// Specialisation constants 14-16, the frame's light layout (render::light_layout): LIGHT_COUNT
// lights (-1: any, the loop reads the frame's count), light i of type (LIGHT_TYPES >> 2i) & 3,
// LIGHT_SPECULAR false when no light has a specular colour. Both stages see them.
layout(constant_id = 14) const int LIGHT_COUNT = -1;
layout(constant_id = 15) const uint LIGHT_TYPES = 0u;
layout(constant_id = 16) const bool LIGHT_SPECULAR = true;

// The first style data vec4s of the object (ObjectData::style) reach the fragment shader as
// f_style(i) when its vertex shader is mesh_style.vert (INK_FORWARD_STYLE_DATA): cel-bands under
// combined reads style[0..6]. Styles that read none use mesh.vert, which does not set them up.
#define INK_FORWARD_STYLE 7
// Vec4s of light data forwarded: two shared (camera position and shininess; the directional
// lights' summed ambient) and light_vec4s() per light, e.g. two directional lights with specular.
// A layout that needs more (the courtyard's four specular lights need 15) reads the frame's
// uniform buffer per pixel instead: each forwarded vec4 costs every triangle its flat setup
// whether a layout uses it or not (about 0.5 % of the floor's frame at 640 x 360).
#define INK_FORWARD_LIGHT_VEC4S 8

// Specialisation constant 18: how many of the object's style vec4s the fragment shader reads
// (f_style(i), i < STYLE_VEC4S); mesh_style.vert forwards only those.
layout(constant_id = 18) const int STYLE_VEC4S = INK_FORWARD_STYLE;

// Locations 0, 1 and 3 are surface.glsl's smooth varyings. One variable per vec4, not arrays,
// and no more of them than needed: lavapipe sets up every varying a shader references, also in
// code a specialisation constant removes (an output array costs all its elements).
layout(location = 2) INK_FLAT uvec2 f_ids;       // x the frame's light count, y the objects[] index
layout(location = 4) INK_FLAT vec4 f_base_color; // draw.base_color (linear RGBA)
layout(location = 5) INK_FLAT vec4 f_emissive;   // rgb draw.emissive, w draw.alpha_cutoff
layout(location = 6) INK_FLAT vec4 f_style0;
layout(location = 7) INK_FLAT vec4 f_style1;
layout(location = 8) INK_FLAT vec4 f_style2;
layout(location = 9) INK_FLAT vec4 f_style3;
layout(location = 10) INK_FLAT vec4 f_style4;
layout(location = 11) INK_FLAT vec4 f_style5;
layout(location = 12) INK_FLAT vec4 f_style6;
layout(location = 13) INK_FLAT vec4 f_light0;
layout(location = 14) INK_FLAT vec4 f_light1;
layout(location = 15) INK_FLAT vec4 f_light2;
layout(location = 16) INK_FLAT vec4 f_light3;
layout(location = 17) INK_FLAT vec4 f_light4;
layout(location = 18) INK_FLAT vec4 f_light5;
layout(location = 19) INK_FLAT vec4 f_light6;
layout(location = 20) INK_FLAT vec4 f_light7;
// Written by mesh_style_srgb.vert only (declared by every vertex shader, so each fragment shader's
// interface matches): the draw's base and emissive colours sRGB-encoded, which cel-bands and the
// hatch styles combine on screen values (three square roots per channel saved per pixel, for two
// vertex outputs). Specialisation constant 19, FORWARD_SRGB: the fragment shader reads them.
layout(location = 21) INK_FLAT vec4 f_base_srgb;     // rgb srgb_encode(draw.base_color.rgb)
layout(location = 22) INK_FLAT vec4 f_emissive_srgb; // rgb srgb_encode(draw.emissive.rgb)
layout(constant_id = 19) const bool FORWARD_SRGB = false;

#ifndef INK_FORWARD_OUT
// Style vec4 i of the object (i < STYLE_VEC4S, constant once unrolled). A fragment shader that
// reads fewer defines INK_STYLE_INPUTS first: an input it names costs each triangle its setup even
// where a specialisation constant removes the read.
#ifndef INK_STYLE_INPUTS
#define INK_STYLE_INPUTS 7
#endif
vec4 f_style(int i) {
#if INK_STYLE_INPUTS == 1
    return f_style0;
#elif INK_STYLE_INPUTS == 6
    switch (i) {
    case 0: return f_style0;
    case 1: return f_style1;
    case 2: return f_style2;
    case 3: return f_style3;
    case 4: return f_style4;
    default: return f_style5;
    }
#else
    switch (i) {
    case 0: return f_style0;
    case 1: return f_style1;
    case 2: return f_style2;
    case 3: return f_style3;
    case 4: return f_style4;
    case 5: return f_style5;
    default: return f_style6;
    }
#endif
}

// Forwarded light vec4 at (constant once the light loop is unrolled).
vec4 f_light(int at) {
    switch (at) {
    case 0: return f_light0;
    case 1: return f_light1;
    case 2: return f_light2;
    case 3: return f_light3;
    case 4: return f_light4;
    case 5: return f_light5;
    case 6: return f_light6;
    default: return f_light7;
    }
}
#endif

// Forwarded vec4s of a light of this type: directional [to light], [diffuse]; point
// [position, k], [diffuse, range], [ambient]; spot also [axis, cos outer] (cos inner in the
// ambient's w); then [specular] when LIGHT_SPECULAR.
int light_vec4s(int type) {
    int n = type == INK_LIGHT_DIRECTIONAL ? 2 : (type == INK_LIGHT_POINT ? 3 : 4);
    return n + (LIGHT_SPECULAR ? 1 : 0);
}

int light_type(int i) {
    return int((LIGHT_TYPES >> (2 * i)) & 3u);
}

// Where light i's vec4s start in f_light[] (constant once the layout is specialised).
int light_slot(int i) {
    int at = 2;
    for (int j = 0; j < i; ++j) {
        at += light_vec4s(light_type(j));
    }
    return at;
}

// The layout is known and its data fits the forwarded vec4s.
bool forward_lights() {
    return LIGHT_COUNT >= 0 && LIGHT_COUNT <= INK_MAX_LIGHTS &&
           light_slot(LIGHT_COUNT) <= INK_FORWARD_LIGHT_VEC4S;
}

#ifdef INK_FORWARD_OUT
#ifdef INK_FORWARD_STYLE_DATA
void set_style(int i, vec4 v) {
    switch (i) {
    case 0: f_style0 = v; break;
    case 1: f_style1 = v; break;
    case 2: f_style2 = v; break;
    case 3: f_style3 = v; break;
    case 4: f_style4 = v; break;
    case 5: f_style5 = v; break;
    default: f_style6 = v; break;
    }
}
#endif

void set_light(int at, vec4 v) {
    switch (at) {
    case 0: f_light0 = v; break;
    case 1: f_light1 = v; break;
    case 2: f_light2 = v; break;
    case 3: f_light3 = v; break;
    case 4: f_light4 = v; break;
    case 5: f_light5 = v; break;
    case 6: f_light6 = v; break;
    default: f_light7 = v; break;
    }
}

// The vertex shader's half: each value read once per vertex batch. They are uniform over a
// draw, so every triangle's flat inputs hold the same values.
void forward_draw() {
    f_ids = uvec2(uint(frame.params.z), draw.object);
    f_base_color = draw.base_color;
    f_emissive = vec4(draw.emissive.rgb, draw.alpha_cutoff);
#ifdef INK_FORWARD_SRGB
    f_base_srgb = vec4(srgb_encode(draw.base_color.rgb), 0.0);
    f_emissive_srgb = vec4(srgb_encode(draw.emissive.rgb), 0.0);
#endif
#ifdef INK_FORWARD_STYLE_DATA
    for (int i = 0; i < min(STYLE_VEC4S, INK_FORWARD_STYLE); ++i) {
        set_style(i, objects[draw.object].style[i]);
    }
#endif
    if (forward_lights()) {
        vec3 ambient = vec3(0.0);
        for (int i = 0; i < LIGHT_COUNT; ++i) {
            GpuLight light = frame.lights[i];
            int type = light_type(i);
            int at = light_slot(i);
            if (type == INK_LIGHT_DIRECTIONAL) {
                set_light(at, vec4(-normalize(light.direction.xyz), 0.0));
                set_light(at + 1, vec4(light.diffuse.rgb, 0.0));
                ambient += light.ambient.rgb; // no fall-off: one sum for all of them
                at += 2;
            } else {
                set_light(at, vec4(light.position.xyz, light.diffuse.w));
                set_light(at + 1, vec4(light.diffuse.rgb, light.specular.w));
                set_light(at + 2, light.ambient);
                at += 3;
                if (type == INK_LIGHT_SPOT) {
                    set_light(at, vec4(normalize(light.direction.xyz), light.direction.w));
                    at += 1;
                }
            }
            if (LIGHT_SPECULAR) {
                set_light(at, vec4(light.specular.rgb, 0.0));
            }
        }
        f_light0 = vec4(frame.camera_pos.xyz, frame.params.y);
        f_light1 = vec4(ambient, 0.0);
    }
}
#endif

#endif
