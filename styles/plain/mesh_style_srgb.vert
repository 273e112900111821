#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex shader of the scene styles that read their style data and the sRGB-encoded base and
// emissive colours (cel-bands, hatch, combined; FORWARD_SRGB): common/mesh_vertex.glsl.
#define INK_FORWARD_STYLE_DATA
#define INK_FORWARD_SRGB
#include "mesh_vertex.glsl"
