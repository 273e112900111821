#version 450
// Writes the colour at the start of set 3's uniform block (SET_OBJECT, placed per draw by a
// dynamic offset).
layout(set = 3, binding = 0, std140) uniform Object { vec4 color; } object;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;
void main() { o_color = object.color; }
