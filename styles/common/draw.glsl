// The push constants of a scene-pass draw (render::DrawConstants). Included by the scene-pass
// shaders (mesh.vert, surface.glsl); full-screen passes declare their own push constants.
#ifndef INK_DRAW_GLSL
#define INK_DRAW_GLSL

// Scene-pass draws: push constants mirroring render::DrawConstants, the ObjectData fields every
// vertex or fragment reads. mesh.vert passes base colour, emissive, id and style on as flat
// varyings (varyings.glsl), where fragment shaders read them; the rest (model, uv transform,
// alpha cutoff) they read here. Shaders read the rest of their object (style data, ids, normal
// matrix) from draw_object.object (frame.glsl), never from objects[]: see there.
layout(push_constant) uniform DrawConstants {
    mat4 model;
    vec4 base_color;
    vec4 emissive;     // w = 1 for unlit
    vec4 uv_transform; // xy offset, zw scale
    uint id;           // the id-target value: ObjectData index + 1, tag (render::id_target_value)
    float alpha_cutoff;
    vec2 style;        // the object's style[0].xy: what a style reads most, once per draw
} draw;

#endif
