#version 450
#extension GL_GOOGLE_include_directive : require
// Outline hull fragment shader: the object's outline colour (display-referred), and the
// geometry target like any object. Inputs: hull.vert's view normal, view depth, object index and
// id. Specialisation constants 11 WRITE_NORMAL and 12 WRITE_ID (surface.glsl's): the frame has
// the geometry target.
#include "frame.glsl"

layout(location = 0) in vec3 v_view_normal;
layout(location = 1) in float v_view_depth;
layout(location = 2) flat in uint v_object;
layout(location = 3) flat in uint v_id;

layout(location = 0) out vec4 o_color;
layout(location = 1) out uvec2 o_geometry;

layout(constant_id = 11) const bool WRITE_NORMAL = false;
layout(constant_id = 12) const bool WRITE_ID = false;

void main() {
    o_color = vec4(objects[v_object].outline.rgb, 1.0);
    if (WRITE_NORMAL || WRITE_ID) {
        o_geometry = ink_geometry(normalize(v_view_normal), v_view_depth, v_id);
    }
}
