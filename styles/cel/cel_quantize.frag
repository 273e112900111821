#version 450
#extension GL_GOOGLE_include_directive : require
// cel-rgb and cel-hsl: cel/cel_main.glsl naming only the style vec4 they read (the dark floor)
// and none of the encoded colours, so no other flat input is set up (forward.glsl).
#define INK_STYLE_INPUTS 1
#define INK_NO_SRGB_INPUTS
#include "cel_main.glsl"
