// Headlight shading of meshes (two-sided; flat normals from screen derivatives where the mesh has
// none) and round, unshaded points (after common.glsl).
in vec3 v_eye_position;
in vec3 v_eye_normal;
in vec3 v_colour;
in vec2 v_uv;
flat in int v_has_normal;

uniform int u_points;
uniform int u_has_texture;
uniform int u_lit;
uniform sampler2D u_texture;
layout(location = 0) out vec4 out_colour;

void main() {
    vec3 colour = v_colour;
    if (u_points != 0) {
        vec2 d = gl_PointCoord * 2.0 - 1.0;
        if (dot(d, d) > 1.0) discard;
    } else {
        if (u_has_texture != 0) colour *= texture(u_texture, v_uv).rgb;
        if (u_lit != 0) {
            vec3 n = v_has_normal != 0 ? normalize(v_eye_normal) : normalize(cross(dFdx(v_eye_position), dFdy(v_eye_position)));
            float lambert = abs(dot(n, normalize(-v_eye_position)));
            colour *= 0.3 + 0.7 * lambert;
        }
    }
    out_colour = vec4(colour, 1.0);
}
