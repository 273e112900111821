#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex shader of the scene styles that read no style data (plain): common/mesh_vertex.glsl.
#include "mesh_vertex.glsl"
