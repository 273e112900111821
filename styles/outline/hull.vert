#version 450
#extension GL_GOOGLE_include_directive : require
// Outline hull vertex shader: the object's vertices pushed out along their outline normals.
// Inputs: ink::scene::Vertex (position, outline normal); objects[gl_InstanceIndex].outline.w is
// the width, in pixels unless ids.w has INK_OUTLINE_WORLD (then in world units). No
// specialisation constants.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal; // the mesh layout's; the hull follows a_outline_normal
layout(location = 2) in vec3 a_outline_normal;
layout(location = 3) in vec2 a_uv;

layout(location = 0) out vec3 v_view_normal;
layout(location = 1) out float v_view_depth;
layout(location = 2) flat out uint v_object;
layout(location = 3) flat out uint v_id; // the object's id (frame.glsl ink_id)

// The hull sits this fraction of its view distance farther away than the surface it comes from:
// it then never wins the depth test against its own object's front faces near the silhouette,
// and still wins against whatever lies behind the object.
const float DEPTH_OFFSET = 0.002;

void main() {
    uint i = gl_InstanceIndex;
    vec4 world = objects[i].model * vec4(a_position, 1.0);
    vec3 n = normalize(mat3(objects[i].normal_matrix) * a_outline_normal);
    float width = objects[i].outline.w;
    bool world_units = (objects[i].ids.w & INK_OUTLINE_WORLD) != 0u;
    if (world_units) {
        world.xyz += n * width;
    }
    vec4 view = frame.view * world;
    vec3 n_view = mat3(frame.view) * n;
    bool perspective = frame.proj[2][3] != 0.0;
    // How far the normal turns away from the eye ray: 1 on the silhouette, 0 facing the camera.
    vec3 ray = perspective ? normalize(view.xyz) : vec3(0.0, 0.0, -1.0);
    float across = sqrt(max(1.0 - dot(n_view, ray) * dot(n_view, ray), 0.0));
    if (perspective) {
        view.xyz *= 1.0 + DEPTH_OFFSET; // along the eye ray: same pixel, farther away
    } else {
        view.z -= DEPTH_OFFSET * max(abs(view.z), 1.0);
    }
    vec4 clip = frame.proj * view;
    if (!world_units && clip.w > 0.0) {
        // The normal's direction on screen at this vertex: d/dt of (clip + t clip_n).xy / w,
        // times w^2, in pixels (x and y scaled apart: the aspect is corrected before
        // normalising). Then `width` pixels along it, back in clip space (NDC x w).
        vec4 clip_n = frame.proj * vec4(n_view, 0.0);
        vec2 dir = (clip_n.xy * clip.w - clip.xy * clip_n.w) * frame.viewport.xy;
        float len = length(dir);
        // A normal facing the camera has no steady direction on screen: near one, the push
        // fades out, so neighbouring vertices cannot be thrown across the object (a flipped
        // triangle there would no longer be culled and would show over it). Vertices that
        // make the silhouette (across ~ 1) get the whole width.
        float push = width * smoothstep(0.1, 0.5, across);
        if (len > 0.0) {
            clip.xy += (dir / len) * (2.0 * push) * frame.viewport.zw * clip.w;
        }
    }
    v_view_normal = n_view;
    v_view_depth = -view.z;
    v_object = i;
    v_id = ink_id(i, objects[i].ids.w);
    gl_Position = clip;
}
