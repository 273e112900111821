#version 450
#extension GL_GOOGLE_include_directive : require
// plain: per-pixel lit base colour (the paper's Figure 1 baseline and the performance baseline).
// Inputs: surface.glsl varyings, frame lights. No specialisation constants.
#include "frame.glsl"
#include "color.glsl"
#include "lighting.glsl"
#include "surface.glsl"

void main() {
    vec4 base = surface_base_color();
    vec3 n = surface_normal();
    vec4 emissive = objects[v_object].emissive;
    vec3 linear;
    if (emissive.w > 0.5) {
        linear = base.rgb; // KHR_materials_unlit
    } else {
        vec3 view_dir = normalize(frame.camera_pos.xyz - v_world_pos);
        LightSum light = gather_light(v_world_pos, n, view_dir);
        linear = base.rgb * (light.diffuse + light.specular) + emissive.rgb;
    }
    o_color = vec4(srgb_encode(linear), base.a);
    write_gbuffer(n);
}
