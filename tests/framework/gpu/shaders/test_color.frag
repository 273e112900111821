#version 450
// Writes the push-constant colour. Push constants: vec4 color.
layout(push_constant) uniform Push { vec4 color; } pc;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;
void main() { o_color = pc.color; }
