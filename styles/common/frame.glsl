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
    vec4 direction; // xyz direction the light travels (directional, spot); w = cos(outer cone)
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

// The id target: ObjectData index + 1 (0 background) in the low INK_ID_OBJECT_BITS, the object's
// tag (the top bits of ids.w, set by a pass: render::ID_TAG_BITS) above them.
#define INK_ID_OBJECT_BITS 22u
#define INK_ID_OBJECT_MASK 0x3FFFFFu

// The geometry target (RGBA32_UINT, render::GeometryTexel): x the view normal's x and y as
// snorm16, y its z, z the id (above), w the view depth's float bits; zero on the background. One
// attachment for the scene to write and one fetch per tap for the edge pass. (Halves cost the
// scene pass 20 M more instructions a frame at 1280 x 720 on lavapipe than snorm16.)
uvec4 ink_geometry(vec3 view_normal, float view_depth, uint id) {
    return uvec4(packSnorm2x16(view_normal.xy), packSnorm2x16(vec2(view_normal.z, 0.0)), id,
                 floatBitsToUint(view_depth));
}
// xyz the view normal, w the view depth.
vec4 ink_geometry_normal_depth(uvec4 g) {
    return vec4(unpackSnorm2x16(g.x), unpackSnorm2x16(g.y).x, uintBitsToFloat(g.w));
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
