// Prepended to every shader of the renderer (after the #version line the loader adds).

// The scalar colour ramp, viridis-like, dark blue to yellow: mirrors render::colourRamp.
vec3 ramp(float t) {
    const vec3 stops[5] = vec3[](vec3(0.267, 0.005, 0.329), vec3(0.231, 0.322, 0.545), vec3(0.129, 0.569, 0.553),
                                 vec3(0.369, 0.788, 0.384), vec3(0.992, 0.906, 0.145));
    float s = clamp(isnan(t) || isinf(t) ? 0.0 : t, 0.0, 1.0) * 4.0;
    int i = min(int(s), 3);
    return stops[i] + (stops[i + 1] - stops[i]) * (s - float(i));
}
