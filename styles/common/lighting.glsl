// The paper's lighting: per light, C_bright += DFO * (L_diff * diffuse + L_spec * specular +
// L_amb) with the diffuse fall-off DFO = min(k / r^2, 1) (1 for directional lights), Lambert
// diffuse and Phong specular. Needs frame.glsl.
// Specialisation constants 14-16 and 20, the frame's light layout (render::light_layout): LIGHT_COUNT
// lights (-1: loop over the frame's count, for any lights), light i of type
// (LIGHT_TYPES >> 2i) & 3, with a specular colour if bit i of LIGHT_SPECULAR is set. With a known
// count the loop unrolls and each light's type folds to one path: llvmpipe shades a whole block
// of pixels at once and would otherwise run every path and gather every light field per pixel. A
// light without specular (a fill sun) skips its reflection and power (a light's specular
// colour of zero adds exactly zero). LIGHT_RANGED false when no light has a range: no range test.
//
// The loop's count (LIGHTS_ANY pipelines) is a parameter, not read here from the frame
// uniforms: Mesa 22.3's lavapipe "inlines" uniform values that control loops and recompiles the
// fragment shader with them at every command buffer, leaking the old code (about 650 KB a frame) and costing milliseconds.
// The vertex shader reads the count and passes it as a flat varying (docs/perf.md, "Soak").
#ifndef INK_LIGHTING_GLSL
#define INK_LIGHTING_GLSL

layout(constant_id = 14) const int LIGHT_COUNT = -1;
layout(constant_id = 15) const uint LIGHT_TYPES = 0u;
layout(constant_id = 16) const uint LIGHT_SPECULAR = 0xffu;
layout(constant_id = 20) const bool LIGHT_RANGED = true;

// Light arriving at a surface point, split so styles can use the diffuse part alone.
struct LightSum {
    vec3 diffuse;  // sum of DFO * (L_diff * diffuse + L_amb)
    vec3 specular; // sum of DFO * L_spec * specular
};

LightSum gather_light(vec3 world_pos, vec3 n, vec3 view_dir, int count) {
    LightSum sum = LightSum(vec3(0.0), vec3(0.0));
    count = LIGHT_COUNT >= 0 ? LIGHT_COUNT : count;
    float shininess = frame.params.y;
    for (int i = 0; i < count; ++i) {
        GpuLight light = frame.lights[i];
        int type = LIGHT_COUNT >= 0 ? int((LIGHT_TYPES >> (2 * i)) & 3u) : int(light.position.w);
        vec3 l;
        float dfo = 1.0;
        float cone = 1.0;
        if (type == INK_LIGHT_DIRECTIONAL) {
            l = -light.direction.xyz; // unit length already (frame.glsl)
        } else {
            vec3 to_light = light.position.xyz - world_pos;
            float r2 = max(dot(to_light, to_light), 1e-8);
            l = to_light * inversesqrt(r2);
            dfo = min(light.diffuse.w / r2, 1.0);
            float range = light.specular.w;
            if (LIGHT_RANGED && range > 0.0 && r2 > range * range) {
                dfo = 0.0;
            }
            if (type == INK_LIGHT_SPOT) {
                float c = dot(-l, light.direction.xyz);
                cone = smoothstep(light.direction.w, light.ambient.w, c);
            }
        }
        float diffuse = max(dot(n, l), 0.0) * cone;
        vec3 r = reflect(-l, n);
        bool shiny = LIGHT_COUNT < 0 || ((LIGHT_SPECULAR >> i) & 1u) != 0;
        float specular = shiny && diffuse > 0.0
                             ? pow(max(dot(r, view_dir), 0.0), shininess) * cone
                             : 0.0;
        sum.diffuse += dfo * (light.diffuse.rgb * diffuse + light.ambient.rgb);
        sum.specular += dfo * light.specular.rgb * specular;
    }
    return sum;
}

#endif
