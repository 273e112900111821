// Frame and object data shared by every style. Mirrors ink/render/gpu_types.hpp (std140/std430).
// set 0 binding 0: FrameUniforms; set 0 binding 1: ObjectData[] (indexed by gl_InstanceIndex via
// firstInstance); set 1 binding 0: base colour texture (sRGB, sampled as linear).
#ifndef INK_FRAME_GLSL
#define INK_FRAME_GLSL

#define INK_MAX_LIGHTS 8
#define INK_LIGHT_DIRECTIONAL 0
#define INK_LIGHT_POINT 1
#define INK_LIGHT_SPOT 2

struct GpuLight {
    vec4 position;  // xyz world position (point, spot); w = type
    vec4 direction; // xyz unit direction the light travels (directional, spot); w = cos(outer
                    // cone). The renderer normalises it (render::unit_light_direction).
    vec4 diffuse;   // rgb L_diff; w = k of the diffuse fall-off DFO = min(k / r^2, 1)
    vec4 specular;  // rgb L_spec; w = range (0: unlimited)
    vec4 ambient;   // rgb L_amb; w = cos(inner cone)
};

layout(set = 0, binding = 0, std140) uniform FrameUniforms {
    mat4 view;
    mat4 proj;
    mat4 view_proj;
    vec4 camera_pos; // xyz world position
    vec4 viewport;   // width, height, 1/width, 1/height
    vec4 params;     // x time (s), y shininess, z light count, w unused
    GpuLight lights[INK_MAX_LIGHTS];
} frame;

#define INK_STYLE_DATA_VEC4S 8

struct ObjectData {
    mat4 model;
    mat4 normal_matrix; // inverse-transpose of model (upper 3x3 used)
    vec4 base_color;    // linear RGBA
    vec4 emissive;      // rgb linear emissive; w = 1 for unlit materials
    vec4 uv_transform;  // xy offset, zw scale
    uvec4 ids;          // x object id, y flags (bit0 has texture, bit1 has uv), z alpha cutoff
                        // (float bits), w outline flags (INK_OUTLINE_*)
    vec4 outline;       // rgb display-referred colour, w width (pixels or world units)
    vec4 style[INK_STYLE_DATA_VEC4S]; // the style's own data (see the style's shader)
};

#define INK_OUTLINE_HULL 1u
#define INK_OUTLINE_EDGES 2u
#define INK_OUTLINE_WORLD 4u

// An object's id (the geometry target's x): ObjectData index + 1 (0 background) in the low
// INK_ID_OBJECT_BITS, the object's tag (the top bits of ids.w, set by a pass:
// render::ID_TAG_BITS) above them.
#define INK_ID_OBJECT_BITS 22u
#define INK_ID_OBJECT_MASK 0x3FFFFFu

// render::id_target_value: the id of ObjectData `index` whose ids.w is `ids_w`.
uint ink_id(uint index, uint ids_w) {
    return ((index + 1u) & INK_ID_OBJECT_MASK) | (ids_w & ~INK_ID_OBJECT_MASK);
}

// The geometry target (RG32_UINT, render::GeometryTexel): x the id (above); y the view normal
// in octahedral form as two snorm8 (bits 16-31) and the view depth's upper 16 float bits,
// rounded (bits 0-15: 8 bits of mantissa, 0.2 % of the depth at most). Zero on the background.
// Eight bytes: lavapipe clears and writes them as fast as one RGBA16F target, where a 16-byte
// texel is cleared pixel by pixel (docs/perf.md). One fetch per tap for the edge pass.
vec2 ink_oct_encode(vec3 n) {
    vec2 p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
    vec2 s = vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
    return n.z < 0.0 ? (1.0 - abs(p.yx)) * s : p;
}

vec3 ink_oct_decode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    float t = max(-n.z, 0.0);
    n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
    return normalize(n);
}

uvec2 ink_geometry(vec3 view_normal, float view_depth, uint id) {
    uint normal = packSnorm4x8(vec4(ink_oct_encode(view_normal), 0.0, 0.0)) << 16;
    return uvec2(id, normal | ((floatBitsToUint(view_depth) + 0x8000u) >> 16));
}

float ink_geometry_depth(uvec2 g) {
    return uintBitsToFloat(g.y << 16);
}

// xyz the view normal, w the view depth.
vec4 ink_geometry_normal_depth(uvec2 g) {
    vec2 e = unpackSnorm4x8(g.y >> 16).xy;
    return vec4(ink_oct_decode(e), ink_geometry_depth(g));
}

layout(set = 0, binding = 1, std430) readonly buffer Objects {
    ObjectData objects[];
};

// The draw's own ObjectData, bound per scene-pass draw (set 3 at the object's offset): what a
// scene-pass fragment shader reads of its object. lavapipe reads a uniform block with one
// branch-free gather per lane and component, a storage buffer lane by lane behind bounds checks:
// about 3.5 times dearer per component (docs/perf.md). A full-screen pass that binds its own
// block there defines INK_OWN_SET_3 first.
#ifndef INK_OWN_SET_3
layout(set = 3, binding = 0, std140) uniform DrawObject {
    ObjectData object;
} draw_object;
#endif

layout(set = 1, binding = 0) uniform sampler2D u_base_color;

#endif
