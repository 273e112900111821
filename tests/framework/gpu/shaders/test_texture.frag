#version 450
// Samples set 2 binding 0 at mip level given by the push constant. Push: float lod.
layout(set = 2, binding = 0) uniform sampler2D u_tex;
layout(push_constant) uniform Push { float lod; } pc;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;
void main() { o_color = textureLod(u_tex, v_uv, pc.lod); }
