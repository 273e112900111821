// The paper's lighting: per light, C_bright += DFO * (L_diff * diffuse + L_spec * specular +
// L_amb) with the diffuse fall-off DFO = min(k / r^2, 1) (1 for directional lights), Lambert
// diffuse and Phong specular. Needs frame.glsl.
// The light layout (specialisation constants 14-16) is declared in forward.glsl: with a known
// count the loop unrolls and each light's type folds to one path (llvmpipe shades a block of pixels
// at once and would otherwise run every path), and up to INK_FORWARD_LIGHTS lights come from flat
// varyings the vertex shader filled instead of per-pixel reads of the frame's uniform buffer.
//
// The loop's count (LIGHTS_ANY pipelines) is a parameter, not read here from the frame
// uniforms: Mesa 22.3's lavapipe "inlines" uniform values that control loops and recompiles the
// fragment shader with them at every command buffer, leaking the old code (about 650 KB a frame)
// and costing milliseconds. The vertex shader passes the count as a flat varying (f_ids.x).
#ifndef INK_LIGHTING_GLSL
#define INK_LIGHTING_GLSL

#include "draw.glsl"
#include "forward.glsl"

// Light arriving at a surface point, split so styles can use the diffuse part alone.
struct LightSum {
    vec3 diffuse;  // sum of DFO * (L_diff * diffuse + L_amb)
    vec3 specular; // sum of DFO * L_spec * specular
};

// The light arriving from one light, from its fields (f_light[] or frame.lights[]).
void add_light(inout LightSum sum, int type, vec3 world_pos, vec3 n, vec3 view_dir,
               float shininess, vec3 to_light_or_pos, float k, vec3 diffuse_color, float range,
               vec3 ambient_color, vec3 specular_color, vec3 axis, float cos_outer,
               float cos_inner) {
    vec3 l;
    float dfo = 1.0;
    float cone = 1.0;
    if (type == INK_LIGHT_DIRECTIONAL) {
        l = to_light_or_pos;
    } else {
        vec3 to_light = to_light_or_pos - world_pos;
        float r2 = max(dot(to_light, to_light), 1e-8);
        l = to_light * inversesqrt(r2);
        dfo = min(k / r2, 1.0);
        if (range > 0.0 && r2 > range * range) {
            dfo = 0.0;
        }
        if (type == INK_LIGHT_SPOT) {
            cone = smoothstep(cos_outer, cos_inner, dot(-l, axis));
        }
    }
    float diffuse = max(dot(n, l), 0.0) * cone;
    vec3 r = reflect(-l, n);
    float specular =
        LIGHT_SPECULAR && diffuse > 0.0 ? pow(max(dot(r, view_dir), 0.0), shininess) * cone : 0.0;
    // Directional lights' ambient is summed once (forwarded) or added by the caller.
    vec3 ambient = type == INK_LIGHT_DIRECTIONAL ? vec3(0.0) : ambient_color;
    sum.diffuse += dfo * (diffuse_color * diffuse + ambient);
    sum.specular += dfo * specular_color * specular;
}

LightSum gather_light(vec3 world_pos, vec3 n, vec3 view_dir, int count) {
    LightSum sum = LightSum(vec3(0.0), vec3(0.0));
    if (forward_lights()) {
        // The layout's lights from the vertex shader's flat varyings (forward.glsl).
        float shininess = f_light(0).w;
        sum.diffuse = f_light(1).rgb;
        for (int i = 0; i < LIGHT_COUNT; ++i) {
            int type = light_type(i);
            int at = light_slot(i);
            vec4 a = f_light(at);
            vec4 b = f_light(at + 1);
            vec4 c = type == INK_LIGHT_DIRECTIONAL ? vec4(0.0) : f_light(at + 2);
            vec4 d = type == INK_LIGHT_SPOT ? f_light(at + 3) : vec4(0.0);
            vec3 spec = LIGHT_SPECULAR ? f_light(at + light_vec4s(type) - 1).rgb : vec3(0.0);
            add_light(sum, type, world_pos, n, view_dir, shininess, a.xyz, a.w, b.rgb, b.w,
                      c.rgb, spec, d.xyz, d.w, c.w);
        }
        return sum;
    }
    count = LIGHT_COUNT >= 0 ? LIGHT_COUNT : count;
    float shininess = frame.params.y;
    for (int i = 0; i < count; ++i) {
        GpuLight light = frame.lights[i];
        int type = LIGHT_COUNT >= 0 ? light_type(i) : int(light.position.w);
        vec3 pos = type == INK_LIGHT_DIRECTIONAL ? -normalize(light.direction.xyz)
                                                 : light.position.xyz;
        if (type == INK_LIGHT_DIRECTIONAL) {
            sum.diffuse += light.ambient.rgb;
        }
        add_light(sum, type, world_pos, n, view_dir, shininess, pos, light.diffuse.w,
                  light.diffuse.rgb, light.specular.w, light.ambient.rgb, light.specular.rgb,
                  normalize(light.direction.xyz), light.direction.w, light.ambient.w);
    }
    return sum;
}

#endif
