#version 450
#extension GL_GOOGLE_include_directive : require
// Edges: lines found in the scene targets, blended over the output, for objects that ask for
// them. Inputs: set 2 binding 0 the scene colour (display-referred), 1 the normal target (view
// normal xyz, view depth w), 2 the id target (ObjectData index + 1, 0 = background);
// objects[].outline (rgb colour, w width) and ids.w (INK_OUTLINE_EDGES, INK_OUTLINE_WORLD);
// push constants EdgeConstants. Specialisation constants: 0 OUTPUT_SRGB (the output encodes on
// write, so the display-referred line colour is decoded first), 1 METHOD (0 depth + normal,
// 1 Sobel on the colour image).
#include "frame.glsl"
#include "color.glsl"

layout(constant_id = 0) const uint OUTPUT_SRGB = 0;
layout(constant_id = 1) const uint METHOD = 0;

layout(set = 2, binding = 0) uniform sampler2D u_color;
layout(set = 2, binding = 1) uniform sampler2D u_normal;
layout(set = 2, binding = 2) uniform usampler2D u_id;

layout(push_constant) uniform EdgeConstants {
    float depth_threshold;  // plane distance / view distance of a depth edge
    float cos_crease;       // cos of the crease angle
    float colour_threshold; // Sobel magnitude of luminance of a colour edge
    int radius;             // taps reach this many pixels (from the widest line this frame)
    float max_width;        // lines are at most this wide, in pixels
} pc;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

ivec2 g_last;

bool wants_edges(uint id) {
    return id != 0u && (objects[id - 1u].ids.w & INK_OUTLINE_EDGES) != 0u;
}

// The object's line width in pixels at a pixel of that view depth.
float line_width(uint id, float view_depth) {
    float w = objects[id - 1u].outline.w;
    if ((objects[id - 1u].ids.w & INK_OUTLINE_WORLD) != 0u) {
        float pixels_per_unit = abs(frame.proj[1][1]) * 0.5 * frame.viewport.y;
        w *= frame.proj[2][3] != 0.0 ? pixels_per_unit / max(view_depth, 1e-6) : pixels_per_unit;
    }
    return min(w, pc.max_width);
}

// View-space position of pixel p at view depth `depth`.
vec3 view_position(ivec2 p, float depth) {
    vec2 ndc = (vec2(p) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
    if (frame.proj[2][3] != 0.0) {
        return vec3(ndc.x / frame.proj[0][0], ndc.y / frame.proj[1][1], -1.0) * depth;
    }
    return vec3((ndc.x - frame.proj[3][0]) / frame.proj[0][0],
                (ndc.y - frame.proj[3][1]) / frame.proj[1][1], -depth);
}

ivec2 clamped(ivec2 p) {
    return clamp(p, ivec2(0), g_last);
}

// Depth + normal: the coverage of the nearest discontinuity within the line's half-width h,
// clamp(h + 1 - distance of the tap across it): 1 for pixels well inside the line, a fade at its
// sides, so a 1 px line is two half-covered pixels instead of a dotted staircase. A pixel of an
// object with edges takes its own width and colour (object_line); a background pixel takes those
// of the object with edges next to it (background_line). Object boundaries are lines of the
// objects that ask for them.

// A pixel of object id_c (which asks for edges): a tap is across a line when it shows another
// object, its normal differs by more than the crease angle, or one pixel lies off the other's
// tangent plane by more than depth_threshold of the view distance. The plane test keeps a flat
// floor seen at a grazing angle free of lines, where the depth itself jumps from pixel to pixel.
// Everything per object is read once, outside the taps: on lavapipe the taps are the cost.
// Whether tap q is across a line from pixel p (see object_line).
bool across(ivec2 q, uint id_c, vec3 pos_c, vec3 n_c, float off_limit) {
    vec4 nd_q = texelFetch(u_normal, q, 0);
    vec3 d = view_position(q, nd_q.w) - pos_c;
    float off_plane = max(abs(dot(d, n_c)), abs(dot(d, nd_q.xyz)));
    bool other = texelFetch(u_id, q, 0).r != id_c;
    return (dot(n_c, nd_q.xyz) < pc.cos_crease) || (off_plane > off_limit) || other;
}

vec4 object_line(ivec2 p, uint id_c) {
    vec4 nd_c = texelFetch(u_normal, p, 0);
    vec3 pos_c = view_position(p, nd_c.w);
    float off_limit = pc.depth_threshold * length(pos_c);
    float h = 0.5 * line_width(id_c, nd_c.w);
    float best = 0.0;
    if (pc.radius == 1) {
        // Lines up to 2 px (the default): the 4 neighbours at distance 1 only (the diagonals add
        // at most 0.59 coverage and double the taps, which are the cost on lavapipe).
        bool any = across(clamped(p + ivec2(1, 0)), id_c, pos_c, nd_c.xyz, off_limit);
        any = across(clamped(p + ivec2(-1, 0)), id_c, pos_c, nd_c.xyz, off_limit) || any;
        any = across(clamped(p + ivec2(0, 1)), id_c, pos_c, nd_c.xyz, off_limit) || any;
        any = across(clamped(p + ivec2(0, -1)), id_c, pos_c, nd_c.xyz, off_limit) || any;
        best = any ? clamp(h, 0.0, 1.0) : 0.0;
    } else {
        for (int y = -pc.radius; y <= pc.radius; ++y) {
            for (int x = -pc.radius; x <= pc.radius; ++x) {
                float coverage = clamp(h + 1.0 - length(vec2(x, y)), 0.0, 1.0);
                if ((x != 0 || y != 0) && coverage > best &&
                    across(clamped(p + ivec2(x, y)), id_c, pos_c, nd_c.xyz, off_limit)) {
                    best = coverage;
                }
            }
        }
    }
    return vec4(objects[id_c - 1u].outline.rgb, best);
}

// A background pixel: the outer half of the silhouette line of a neighbouring object with edges.
vec4 background_line(ivec2 p) {
    if (pc.radius == 1) {
        // Lines up to 2 px: the 4 neighbours at distance 1, the first that asks for edges.
        const ivec2 CROSS[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
        ivec2 at = p;
        uint owner = 0u;
        for (int i = 0; i < 4; ++i) {
            ivec2 q = clamped(p + CROSS[i]);
            uint id_q = texelFetch(u_id, q, 0).r;
            if (owner == 0u && wants_edges(id_q)) {
                owner = id_q;
                at = q;
            }
        }
        if (owner == 0u) {
            return vec4(0.0);
        }
        float h = 0.5 * line_width(owner, texelFetch(u_normal, at, 0).w);
        return vec4(objects[owner - 1u].outline.rgb, clamp(h, 0.0, 1.0));
    }
    float h_most = 0.5 * pc.max_width; // bounds every tap's coverage
    float best = 0.0;
    uint owner_best = 0u;
    for (int y = -pc.radius; y <= pc.radius; ++y) {
        for (int x = -pc.radius; x <= pc.radius; ++x) {
            float dist = length(vec2(x, y));
            if (dist == 0.0 || h_most + 1.0 - dist <= best) {
                continue;
            }
            ivec2 q = clamped(p + ivec2(x, y));
            uint id_q = texelFetch(u_id, q, 0).r;
            if (!wants_edges(id_q)) {
                continue;
            }
            float h = 0.5 * line_width(id_q, texelFetch(u_normal, q, 0).w);
            float coverage = clamp(h + 1.0 - dist, 0.0, 1.0);
            if (coverage > best) {
                best = coverage;
                owner_best = id_q;
            }
        }
    }
    return vec4(owner_best != 0u ? objects[owner_best - 1u].outline.rgb : vec3(0.0), best);
}

vec4 depth_normal_line(ivec2 p, uint id_c) {
    return id_c != 0u ? object_line(p, id_c) : background_line(p);
}

float luminance(ivec2 p) {
    return dot(texelFetch(u_color, clamped(p), 0).rgb, vec3(0.2126, 0.7152, 0.0722));
}

// Colour: Sobel on the luminance of the display-referred image, taps `k` pixels apart so the
// response is 2k pixels wide; a line narrower than that fades to its width.
vec4 colour_line(ivec2 p, uint id_c) {
    uint owner = id_c;
    ivec2 at = p;
    if (owner == 0u) {
        for (int j = -1; j <= 1 && owner == 0u; ++j) {
            for (int i = -1; i <= 1 && owner == 0u; ++i) {
                ivec2 q = clamped(p + ivec2(i, j) * pc.radius);
                uint id_q = texelFetch(u_id, q, 0).r;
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
    float w = line_width(owner, texelFetch(u_normal, at, 0).w);
    int k = max(1, int(round(0.5 * w)));
    float l[9];
    for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) {
            l[j * 3 + i] = luminance(p + ivec2(i - 1, j - 1) * k);
        }
    }
    float gx = (l[2] + 2.0 * l[5] + l[8]) - (l[0] + 2.0 * l[3] + l[6]);
    float gy = (l[6] + 2.0 * l[7] + l[8]) - (l[0] + 2.0 * l[1] + l[2]);
    // A full black-to-white step gives 4; scaled so it gives 1.
    float magnitude = length(vec2(gx, gy)) * 0.25;
    if (magnitude <= pc.colour_threshold) {
        return vec4(0.0);
    }
    return vec4(objects[owner - 1u].outline.rgb, clamp(w / (2.0 * float(k)), 0.0, 1.0));
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    g_last = textureSize(u_id, 0) - 1;
    uint id_c = texelFetch(u_id, p, 0).r;
    // An object without edges gets no line, not even from a neighbour that has them.
    if (id_c != 0u && !wants_edges(id_c)) {
        discard;
    }
    vec4 line = METHOD == 0u ? depth_normal_line(p, id_c) : colour_line(p, id_c);
    if (line.a <= 0.0) {
        discard;
    }
    o_color = vec4(OUTPUT_SRGB == 1u ? srgb_decode(line.rgb) : line.rgb, line.a);
}
