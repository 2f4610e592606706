// Opaque meshes and point clouds (after common.glsl). Attributes a mesh or cloud lacks are left
// disabled and read as their constant defaults.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;   // normalised bytes
layout(location = 3) in vec2 a_uv;
layout(location = 4) in float a_scalar;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform vec2 u_viewport_size;
uniform int u_colour_mode;       // 0 own (vertex colour, else material colour × texture), 1 uniform, 2 scalar ramp
uniform int u_has_vertex_colour;
uniform int u_has_normal;
uniform vec3 u_uniform_colour;
uniform float u_scalar_min;
uniform float u_scalar_max;
uniform float u_point_size;      // pixels, or metres when u_point_size_metres != 0
uniform int u_point_size_metres;

out vec3 v_eye_position;
out vec3 v_eye_normal;
out vec3 v_colour;
out vec2 v_uv;
flat out int v_has_normal;

void main() {
    vec4 eye = u_model_view * vec4(a_position, 1.0);
    v_eye_position = eye.xyz;
    v_eye_normal = mat3(u_model_view) * a_normal;  // orientation only; renormalised per fragment
    v_has_normal = u_has_normal;
    v_uv = a_uv;
    if (u_colour_mode == 1) {
        v_colour = u_uniform_colour;
    } else if (u_colour_mode == 2) {
        float span = u_scalar_max - u_scalar_min;
        v_colour = ramp(span != 0.0 ? (a_scalar - u_scalar_min) / span : 0.0);
    } else {
        v_colour = u_has_vertex_colour != 0 ? a_colour : u_uniform_colour;
    }
    gl_Position = u_projection * eye;
    float depth = max(-eye.z, 1e-4);
    gl_PointSize = u_point_size_metres != 0 ? max(1.0, u_point_size * u_projection[1][1] * 0.5 * u_viewport_size.y / depth)
                                            : u_point_size;
}
