#version 450
#extension GL_GOOGLE_include_directive : require
// Edges: lines found in the scene targets, blended over the output, for objects that ask for
// them. Inputs: set 2 binding 0 the scene colour (display-referred), 1 the geometry target
// (frame.glsl ink_geometry: view normal, view depth, and the id: ObjectData index + 1, 0 =
// background, and above it the object's tag: its line look, 0 for an object without edges),
// one fetch per tap; set 3 the looks by tag (EdgePass::looks: rgb colour, w width, negative in
// world units); the per-frame values as edges.vert's flat varyings. Specialisation constants:
// 0 OUTPUT_SRGB (the output encodes on write, so the display-referred line colour is decoded
// first), 1 METHOD (0 depth + normal, 1 Sobel on the colour image), 2 WIDE (0: lines up to 2 px,
// the 4 neighbours only; 1: every tap within v_radius).
//
// lavapipe runs both sides of every branch (as masks) and reads buffers with a gather per lane,
// so the shader is written for that: one set of taps serves object and background pixels, the
// tap radius is a pipeline choice, nothing per frame is read from a buffer here, and whether a
// pixel's object has edges is in its id, so only a line's look is read, from a uniform block.
#define INK_OWN_SET_3
#include "frame.glsl"
#include "color.glsl"

layout(constant_id = 0) const uint OUTPUT_SRGB = 0;
layout(constant_id = 1) const uint METHOD = 0;
layout(constant_id = 2) const uint WIDE = 0;

layout(set = 2, binding = 0) uniform sampler2D u_color;
layout(set = 2, binding = 1) uniform usampler2D u_geometry;
layout(set = 3, binding = 0, std140) uniform EdgeLooks {
    vec4 looks[1024]; // by tag (render::ID_TAG_MAX + 1)
} edge_looks;

layout(location = 0) in vec3 v_origin;
layout(location = 1) in vec3 v_direction;
layout(location = 2) flat in vec4 v_step;
layout(location = 3) flat in vec4 v_limits; // depth threshold, cos crease, colour threshold,
                                            // max width
layout(location = 4) flat in vec2 v_world;
layout(location = 5) flat in int v_radius;
layout(location = 0) out vec4 o_color;

ivec2 g_p;
ivec2 g_last;

bool wants_edges(uint id) {
    return (id >> INK_ID_OBJECT_BITS) != 0u;
}

vec4 look(uint id) {
    return edge_looks.looks[id >> INK_ID_OBJECT_BITS];
}

// The line width in pixels of look `l` at a pixel of that view depth.
float line_width(vec4 l, float view_depth) {
    float w = abs(l.w);
    if (l.w < 0.0) { // world units
        w *= v_world.y != 0.0 ? v_world.x / max(view_depth, 1e-6) : v_world.x;
    }
    return min(w, v_limits.w);
}

// View-space position of pixel q (a neighbour of this pixel) at view depth `depth`.
vec3 view_position(ivec2 q, float depth) {
    vec2 off = vec2(q - g_p);
    vec3 origin = vec3(v_origin.xy + off * v_step.xy, v_origin.z);
    vec3 direction = vec3(v_direction.xy + off * v_step.zw, v_direction.z);
    return origin + depth * direction;
}

ivec2 clamped(ivec2 p) {
    return clamp(p, ivec2(0), g_last);
}

// Depth + normal: the coverage of the nearest discontinuity within the line's half-width h,
// clamp(h + 1 - distance of the tap across it): 1 for pixels well inside the line, a fade at its
// sides, so a 1 px line is two half-covered pixels instead of a dotted staircase. A pixel of an
// object with edges takes its own width and colour; a background pixel takes those of the object
// with edges next to it. Object boundaries are lines of the objects that ask for them.
//
// A pixel of object id_c (which asks for edges): a tap is across a line when it shows another
// object, its normal differs by more than the crease angle, or one pixel lies off the other's
// tangent plane by more than the depth threshold of the view distance. The plane test keeps a
// flat floor seen at a grazing angle free of lines, where the depth itself jumps from pixel to
// pixel.
struct Centre {
    uint id;
    vec3 pos;
    vec3 n;
    float off_limit;
};

bool across(Centre c, ivec2 q, uint id_q, vec4 nd_q) {
    vec3 d = view_position(q, nd_q.w) - c.pos;
    float off_plane = max(abs(dot(d, c.n)), abs(dot(d, nd_q.xyz)));
    return (dot(c.n, nd_q.xyz) < v_limits.y) || (off_plane > c.off_limit) || id_q != c.id;
}

// Lines up to 2 px (the default): the 4 neighbours at distance 1 only (the diagonals add at most
// 0.59 coverage and double the taps, which are the cost on lavapipe). Each tap's id and normal
// serve both cases: across a line (object pixel) and the first neighbour with edges (background).
vec4 narrow_line(Centre c, float depth_c) {
    const ivec2 CROSS[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    bool any = false;
    uint owner = 0u;
    float owner_depth = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 q = clamped(g_p + CROSS[i]);
        uvec2 g_q = texelFetch(u_geometry, q, 0).xy;
        uint id_q = g_q.x;
        vec4 nd_q = ink_geometry_normal_depth(g_q);
        any = across(c, q, id_q, nd_q) || any;
        bool first = owner == 0u && wants_edges(id_q);
        owner = first ? id_q : owner;
        owner_depth = first ? nd_q.w : owner_depth;
    }
    uint line_id = c.id != 0u ? c.id : owner;
    if (line_id == 0u || (c.id != 0u && !any)) {
        return vec4(0.0);
    }
    vec4 l = look(line_id);
    float h = 0.5 * line_width(l, c.id != 0u ? depth_c : owner_depth);
    return vec4(l.rgb, clamp(h, 0.0, 1.0));
}

// Wider lines: every tap within v_radius.
vec4 wide_object_line(Centre c, float depth_c) {
    vec4 l = look(c.id);
    float h = 0.5 * line_width(l, depth_c);
    float best = 0.0;
    for (int y = -v_radius; y <= v_radius; ++y) {
        for (int x = -v_radius; x <= v_radius; ++x) {
            float coverage = clamp(h + 1.0 - length(vec2(x, y)), 0.0, 1.0);
            if ((x != 0 || y != 0) && coverage > best) {
                ivec2 q = clamped(g_p + ivec2(x, y));
                uvec2 g_q = texelFetch(u_geometry, q, 0).xy;
                if (across(c, q, g_q.x, ink_geometry_normal_depth(g_q))) {
                    best = coverage;
                }
            }
        }
    }
    return vec4(l.rgb, best);
}

// A background pixel: the outer half of the silhouette line of a neighbouring object with edges.
vec4 wide_background_line() {
    float h_most = 0.5 * v_limits.w; // bounds every tap's coverage
    float best = 0.0;
    uint owner_best = 0u;
    for (int y = -v_radius; y <= v_radius; ++y) {
        for (int x = -v_radius; x <= v_radius; ++x) {
            float dist = length(vec2(x, y));
            if (dist == 0.0 || h_most + 1.0 - dist <= best) {
                continue;
            }
            ivec2 q = clamped(g_p + ivec2(x, y));
            uvec2 g_q = texelFetch(u_geometry, q, 0).xy;
            uint id_q = g_q.x;
            if (!wants_edges(id_q)) {
                continue;
            }
            float h = 0.5 * line_width(look(id_q), ink_geometry_depth(g_q));
            float coverage = clamp(h + 1.0 - dist, 0.0, 1.0);
            if (coverage > best) {
                best = coverage;
                owner_best = id_q;
            }
        }
    }
    return vec4(look(owner_best).rgb, best); // tag 0's entry is zero
}

vec4 depth_normal_line(uint id_c, vec4 nd_c) {
    Centre c;
    c.id = id_c;
    c.pos = view_position(g_p, nd_c.w);
    c.n = nd_c.xyz;
    c.off_limit = v_limits.x * length(c.pos);
    if (WIDE == 0u) {
        return narrow_line(c, nd_c.w);
    }
    return id_c != 0u ? wide_object_line(c, nd_c.w) : wide_background_line();
}

float luminance(ivec2 p) {
    return dot(texelFetch(u_color, clamped(p), 0).rgb, vec3(0.2126, 0.7152, 0.0722));
}

// Colour: Sobel on the luminance of the display-referred image, taps `k` pixels apart so the
// response is 2k pixels wide; a line narrower than that fades to its width.
vec4 colour_line(uint id_c) {
    uint owner = id_c;
    ivec2 at = g_p;
    if (owner == 0u) {
        for (int j = -1; j <= 1 && owner == 0u; ++j) {
            for (int i = -1; i <= 1 && owner == 0u; ++i) {
                ivec2 q = clamped(g_p + ivec2(i, j) * v_radius);
                uint id_q = texelFetch(u_geometry, q, 0).x;
                if (wants_edges(id_q)) {
                    owner = id_q;
                    at = q;
                }
            }
        }
        if (owner == 0u) {
            return vec4(0.0);
        }
    }
    vec4 owner_look = look(owner);
    float w = line_width(owner_look, ink_geometry_depth(texelFetch(u_geometry, at, 0).xy));
    int k = max(1, int(round(0.5 * w)));
    float l[9];
    for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) {
            l[j * 3 + i] = luminance(g_p + ivec2(i - 1, j - 1) * k);
        }
    }
    float gx = (l[2] + 2.0 * l[5] + l[8]) - (l[0] + 2.0 * l[3] + l[6]);
    float gy = (l[6] + 2.0 * l[7] + l[8]) - (l[0] + 2.0 * l[1] + l[2]);
    // A full black-to-white step gives 4; scaled so it gives 1.
    float magnitude = length(vec2(gx, gy)) * 0.25;
    if (magnitude <= v_limits.z) {
        return vec4(0.0);
    }
    return vec4(owner_look.rgb, clamp(w / (2.0 * float(k)), 0.0, 1.0));
}

void main() {
    g_p = ivec2(gl_FragCoord.xy);
    g_last = textureSize(u_geometry, 0) - 1;
    uvec2 g_c = texelFetch(u_geometry, g_p, 0).xy;
    uint id_c = g_c.x;
    // An object without edges gets no line, not even from a neighbour that has them.
    if (id_c != 0u && !wants_edges(id_c)) {
        discard;
    }
    vec4 line = METHOD == 0u ? depth_normal_line(id_c, ink_geometry_normal_depth(g_c))
                             : colour_line(id_c);
    if (line.a <= 0.0) {
        discard;
    }
    o_color = vec4(OUTPUT_SRGB == 1u ? srgb_decode(line.rgb) : line.rgb, line.a);
}
