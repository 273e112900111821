#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex shader of the scene styles that read their style data with f_style(i) (cel-rgb,
// cel-hsl): common/mesh_vertex.glsl, forwarding STYLE_VEC4S style vec4s.
#define INK_FORWARD_STYLE_DATA
#include "mesh_vertex.glsl"
