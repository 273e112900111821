// RGB <-> HSL after McMullan & Ooi, "Hand Drawn Rendering" (2012), eq. 4-9 and 10-13. Hue is in
// turns [0, 1) (H = 60 deg * H' = 360 deg * hue), saturation and lightness in [0, 1]. Branches
// depend on the pixel's colour only, never on the style. C++ reference: styles/common/color_math.hpp.
#ifndef INK_HSL_GLSL
#define INK_HSL_GLSL

// RGB in [0, 1] to HSL (eq. 4-9); greys (C = 0) get hue 0 and saturation 0.
vec3 rgb_to_hsl(vec3 c) {
    float max_c = max(max(c.r, c.g), c.b); // eq. 4: M = max(R, G, B)
    float min_c = min(min(c.r, c.g), c.b); // eq. 5: m = min(R, G, B)
    float chroma = max_c - min_c;          // eq. 6: C = M - m
    // eq. 7: H' by the sextant of the largest channel, H = 60 deg * H' (here in turns).
    float h = 0.0;
    if (chroma > 0.0) {
        if (max_c == c.r) {
            h = mod((c.g - c.b) / chroma, 6.0);
        } else if (max_c == c.g) {
            h = (c.b - c.r) / chroma + 2.0;
        } else {
            h = (c.r - c.g) / chroma + 4.0;
        }
        h = h / 6.0;
        h = h - floor(h); // mod() may round up to exactly 6
    }
    float l = 0.5 * (max_c + min_c); // eq. 8: L = (M + m) / 2
    // eq. 9: S = C / (1 - |2L - 1|), 0 for black and white where the denominator vanishes.
    float d = 1.0 - abs(2.0 * l - 1.0);
    float s = d > 0.0 ? clamp(chroma / d, 0.0, 1.0) : 0.0;
    return vec3(h, s, l);
}

// HSL (hue in turns) to RGB (eq. 10-13).
vec3 hsl_to_rgb(vec3 hsl) {
    float l = hsl.z;
    float chroma = (1.0 - abs(2.0 * l - 1.0)) * hsl.y;        // eq. 10
    float hp = mod(hsl.x, 1.0) * 6.0;                         // H' = H / 60 deg
    float x = chroma * (1.0 - abs(mod(hp, 2.0) - 1.0));       // eq. 11
    vec3 rgb1;                                                // eq. 12
    if (hp < 1.0) {
        rgb1 = vec3(chroma, x, 0.0);
    } else if (hp < 2.0) {
        rgb1 = vec3(x, chroma, 0.0);
    } else if (hp < 3.0) {
        rgb1 = vec3(0.0, chroma, x);
    } else if (hp < 4.0) {
        rgb1 = vec3(0.0, x, chroma);
    } else if (hp < 5.0) {
        rgb1 = vec3(x, 0.0, chroma);
    } else {
        rgb1 = vec3(chroma, 0.0, x);
    }
    float m = l - 0.5 * chroma; // eq. 13: (R, G, B) = (R1 + m, G1 + m, B1 + m)
    return rgb1 + vec3(m);
}

#endif
