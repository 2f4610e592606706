// Gaussian falloff and premultiplied output; blended back to front with (ONE, ONE_MINUS_SRC_ALPHA).
flat in vec3 v_colour;
flat in float v_opacity;
flat in vec3 v_conic;
flat in vec2 v_centre;
uniform vec2 u_viewport_origin;
layout(location = 0) out vec4 out_colour;

void main() {
    vec2 d = gl_FragCoord.xy - u_viewport_origin - v_centre;
    float power = -0.5 * (v_conic.x * d.x * d.x + v_conic.z * d.y * d.y) - v_conic.y * d.x * d.y;
    if (power > 0.0) discard;
    float alpha = min(0.99, v_opacity * exp(power));
    if (alpha < 1.0 / 255.0) discard;
    out_colour = vec4(v_colour * alpha, alpha);
}
