#version 450
#extension GL_GOOGLE_include_directive : require
// The edge pass's full-screen triangle. Everything edges.frag needs that is the same for every
// pixel is read here, once per vertex, and handed on as flat varyings: on lavapipe a fragment
// shader reads any buffer (uniform, push constant) with a gather per lane. A pixel's view-space
// position is origin + depth * direction, both affine in screen space, so they interpolate
// exactly; a neighbour's differ by the per-pixel steps.
#include "frame.glsl"

layout(push_constant) uniform EdgeConstants {
    float depth_threshold;
    float cos_crease;
    float colour_threshold;
    int radius;
    float max_width;
} pc;

layout(location = 0) out vec3 v_origin;       // view position at depth 0 (orthographic)
layout(location = 1) out vec3 v_direction;    // view position per unit of view depth
layout(location = 2) flat out vec4 v_step;    // per pixel of offset: xy origin.xy, zw direction.xy
layout(location = 3) flat out vec4 v_limits;  // depth threshold, cos crease, colour threshold,
                                              // max width
layout(location = 4) flat out vec2 v_world;   // pixels per world unit at depth 1 (or anywhere,
                                              // orthographic), 1 when perspective
layout(location = 5) flat out int v_radius;

void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    vec2 ndc = p * 2.0 - 1.0;
    gl_Position = vec4(ndc, 0.0, 1.0);
    bool perspective = frame.proj[2][3] != 0.0;
    vec2 inv_scale = 1.0 / vec2(frame.proj[0][0], frame.proj[1][1]);
    vec2 per_pixel = 2.0 * frame.viewport.zw * inv_scale; // a pixel in x, in y
    if (perspective) {
        v_origin = vec3(0.0);
        v_direction = vec3(ndc * inv_scale, -1.0);
        v_step = vec4(0.0, 0.0, per_pixel);
    } else {
        v_origin = vec3((ndc - vec2(frame.proj[3][0], frame.proj[3][1])) * inv_scale, 0.0);
        v_direction = vec3(0.0, 0.0, -1.0);
        v_step = vec4(per_pixel, 0.0, 0.0);
    }
    v_limits = vec4(pc.depth_threshold, pc.cos_crease, pc.colour_threshold, pc.max_width);
    v_world = vec2(abs(frame.proj[1][1]) * 0.5 * frame.viewport.y, perspective ? 1.0 : 0.0);
    v_radius = pc.radius;
}
