// One instanced quad per splat (after common.glsl), in back-to-front order. Mirrors render::projectSplat and
// render::shColour (core/src/render/splat_math.cpp) step for step; keep them in sync.

// 3 per splat: (mean xyz, Σxx), (Σxy, Σxz, Σyy, Σyz), (Σzz, half2 dc rg, half2 dc b + alpha, 0), float bits
layout(std430, binding = 0) readonly buffer Splats { uvec4 splat_data[]; };
layout(std430, binding = 1) readonly buffer Harmonics { float sh[]; };       // per splat: bands 1.. (K x 3), as GaussianCloud::sh_rest
layout(std430, binding = 2) readonly buffer Order { uint order[]; };
layout(std430, binding = 3) readonly buffer Scalars { float scalars[]; };
layout(std430, binding = 4) readonly buffer Mask { uint mask_bits[]; };      // 1 bit per splat

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform vec2 u_viewport_size;
uniform vec3 u_eye_in_model;
uniform int u_sh_degree;
uniform int u_colour_mode;     // 0 SH, 1 scalar ramp, 2 tint
uniform float u_scalar_min;
uniform float u_scalar_max;
uniform vec3 u_tint;
uniform int u_mask_mode;       // 0 none, 1 hide, 2 dim, 3 highlight
uniform vec3 u_highlight;
uniform float u_dim_opacity;
uniform float u_opacity;         // factor on every splat's opacity
uniform int u_antialiased;

flat out vec3 v_colour;
flat out float v_opacity;
flat out vec3 v_conic;
flat out vec2 v_centre;

const float kLowPassPixels = 0.3;
const float kFrustumClamp = 1.3;
const float kExtentSigmas = 3.0;
const float kNearDepth = 0.01;


vec3 shColour(uint i, vec3 dc, vec3 d) {
    const float c0 = 0.28209479177387814, c1 = 0.4886025119029199;
    const float c2[5] = float[](1.0925484305920792, -1.0925484305920792, 0.31539156525252005, -1.0925484305920792, 0.5462742152960396);
    const float c3[7] = float[](-0.5900435899266435, 2.890611442640554, -0.4570457994644658, 0.3731763325901154,
                                -0.4570457994644658, 1.445305721320277, -0.5900435899266435);
    float basis[15];
    for (int k = 0; k < 15; ++k) basis[k] = 0.0;
    float x = d.x, y = d.y, z = d.z;
    if (u_sh_degree > 0) {
        basis[0] = -c1 * y;
        basis[1] = c1 * z;
        basis[2] = -c1 * x;
    }
    if (u_sh_degree > 1) {
        float xx = x * x, yy = y * y, zz = z * z;
        basis[3] = c2[0] * x * y;
        basis[4] = c2[1] * y * z;
        basis[5] = c2[2] * (2.0 * zz - xx - yy);
        basis[6] = c2[3] * x * z;
        basis[7] = c2[4] * (xx - yy);
        if (u_sh_degree > 2) {
            basis[8] = c3[0] * y * (3.0 * xx - yy);
            basis[9] = c3[1] * x * y * z;
            basis[10] = c3[2] * y * (4.0 * zz - xx - yy);
            basis[11] = c3[3] * z * (2.0 * zz - 3.0 * xx - 3.0 * yy);
            basis[12] = c3[4] * x * (4.0 * zz - xx - yy);
            basis[13] = c3[5] * z * (xx - yy);
            basis[14] = c3[6] * x * (xx - 3.0 * yy);
        }
    }
    int k_count = (u_sh_degree + 1) * (u_sh_degree + 1) - 1;
    uint base = i * uint(3 * k_count);
    vec3 colour;
    for (int c = 0; c < 3; ++c) {
        float v = 0.5 + c0 * dc[c];
        for (int k = 0; k < k_count; ++k) v += basis[k] * sh[base + uint(k * 3 + c)];
        colour[c] = max(0.0, v);
    }
    return colour;
}

void cull() {
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // beyond the far plane: no fragments
}

// Dimmed splats read as ghosts: grey at 60 % of their luminance (opacity alone is not enough, a
// dense reconstruction stacks tens of them per pixel). As render::dimmedColour.
vec3 dimmedColour(vec3 c) { return vec3(0.6 * dot(c, vec3(0.2126, 0.7152, 0.0722))); }

void main() {
    const vec2 corners[4] = vec2[](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));
    uint i = order[gl_InstanceID];
    vec4 s0 = uintBitsToFloat(splat_data[3 * i]);
    vec4 s1 = uintBitsToFloat(splat_data[3 * i + 1]);
    uvec4 s2 = splat_data[3 * i + 2];
    vec2 dc_rg = unpackHalf2x16(s2.y), dc_b_alpha = unpackHalf2x16(s2.z);
    vec3 mean = s0.xyz;
    vec3 dc = vec3(dc_rg, dc_b_alpha.x);
    float opacity = dc_b_alpha.y * u_opacity;
    bool masked = u_mask_mode != 0 && (mask_bits[i >> 5] & (1u << (i & 31u))) != 0u;
    if (masked && u_mask_mode == 1) { cull(); return; }
    if (masked && u_mask_mode == 2) opacity *= u_dim_opacity;
    vec4 t = u_model_view * vec4(mean, 1.0);
    float depth = -t.z;
    if (!(depth > kNearDepth)) { cull(); return; }
    vec4 clip = u_projection * t;
    if (!(clip.w > 0.0)) { cull(); return; }
    float fx = 0.5 * u_viewport_size.x * u_projection[0][0], fy = 0.5 * u_viewport_size.y * u_projection[1][1];
    float p02 = u_projection[2][0], p12 = u_projection[2][1];  // column-major: [column][row]
    float xz = clamp(t.x / depth, (-kFrustumClamp + p02) / u_projection[0][0], (kFrustumClamp + p02) / u_projection[0][0]);
    float yz = clamp(t.y / depth, (-kFrustumClamp + p12) / u_projection[1][1], (kFrustumClamp + p12) / u_projection[1][1]);
    // J (2x3) as two rows; W the model-view's linear part.
    vec3 j0 = vec3(fx / depth, 0.0, fx * xz / depth);
    vec3 j1 = vec3(0.0, fy / depth, fy * yz / depth);
    mat3 w = mat3(u_model_view);
    vec3 jw0 = transpose(w) * j0;  // row 0 of J W
    vec3 jw1 = transpose(w) * j1;
    mat3 sigma = mat3(s0.w, s1.x, s1.y, s1.x, s1.z, s1.w, s1.y, s1.w, uintBitsToFloat(s2.x));
    float a = dot(jw0, sigma * jw0), b = dot(jw0, sigma * jw1), c = dot(jw1, sigma * jw1);
    float det_unfiltered = a * c - b * b;
    a += kLowPassPixels;
    c += kLowPassPixels;
    float det = a * c - b * b;
    if (!(det > 0.0)) { cull(); return; }
    float mid = 0.5 * (a + c);
    float lambda = mid + sqrt(max(0.1, mid * mid - det));
    float radius = ceil(kExtentSigmas * sqrt(lambda));
    vec2 centre = 0.5 * u_viewport_size * (clip.xy / clip.w + 1.0);
    if (u_antialiased != 0) opacity *= sqrt(max(det_unfiltered, 0.0) / det);
    if (centre.x + radius <= 0.0 || centre.x - radius >= u_viewport_size.x || centre.y + radius <= 0.0 ||
        centre.y - radius >= u_viewport_size.y || opacity <= 0.0) { cull(); return; }

    if (masked && u_mask_mode == 3) {
        v_colour = u_highlight;
    } else if (u_colour_mode == 1) {
        float span = u_scalar_max - u_scalar_min;
        v_colour = ramp(span != 0.0 ? (scalars[i] - u_scalar_min) / span : 0.0);
    } else if (u_colour_mode == 2) {
        v_colour = u_tint;
    } else {
        v_colour = shColour(i, dc, normalize(mean - u_eye_in_model));
    }
    if (masked && u_mask_mode == 2) v_colour = dimmedColour(v_colour);
    v_opacity = opacity;
    v_conic = vec3(c / det, -b / det, a / det);
    v_centre = centre;
    vec2 corner = centre + corners[gl_VertexID] * radius;
    gl_Position = vec4(corner / u_viewport_size * 2.0 - 1.0, clip.z / clip.w, 1.0);
}
