#version 450
// HUD vertex shader: Dear ImGui's draw data. Inputs: ImDrawVert (a_pos in output pixels, a_uv
// into the font atlas, a_color RGBA8 unorm); push constants scale and translate map pixels to
// Vulkan clip space (y down, so no flip). No specialisation constants.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;

layout(push_constant) uniform HudTransform {
    vec2 scale;
    vec2 translate;
} u_transform;

layout(location = 0) out vec2 v_uv;
layout(location = 1) out vec4 v_color;

void main() {
    v_uv = a_uv;
    v_color = a_color;
    gl_Position = vec4(a_pos * u_transform.scale + u_transform.translate, 0.0, 1.0);
}
