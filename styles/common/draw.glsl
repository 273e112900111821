// The push constants of a scene-pass draw (render::DrawConstants). Included by the scene-pass
// shaders (mesh.vert, surface.glsl); full-screen passes declare their own push constants.
#ifndef INK_DRAW_GLSL
#define INK_DRAW_GLSL

// Scene-pass draws: push constants mirroring render::DrawConstants, the ObjectData fields every
// vertex or fragment reads. llvmpipe loads them once per draw; a read of objects[] gathers per
// pixel, so shaders read objects[v_object] only for the rest (style data, ids, normal matrix).
layout(push_constant) uniform DrawConstants {
    mat4 model;
    vec4 base_color;
    vec4 emissive;     // w = 1 for unlit
    vec4 uv_transform; // xy offset, zw scale
    uint object;       // index into objects[]
    float alpha_cutoff;
    vec2 style;        // objects[object].style[0].xy: what a style reads most, once per draw
} draw;

#endif
