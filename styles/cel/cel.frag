#version 450
#extension GL_GOOGLE_include_directive : require
// cel-bands (and any cel model): cel/cel_main.glsl with the style inputs cel-bands reads (dark
// floor, thresholds, up to four band colours: style[0..5]).
#define INK_STYLE_INPUTS 6
#include "cel_main.glsl"
