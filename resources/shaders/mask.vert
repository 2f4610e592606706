// The 3D Slider's mask mesh (after common.glsl): carries its UVs to the fragment stage.
layout(location = 0) in vec3 a_position;
layout(location = 3) in vec2 a_uv;
uniform mat4 u_model_view;
uniform mat4 u_projection;
out vec2 v_uv;

void main() {
    v_uv = a_uv;
    gl_Position = u_projection * u_model_view * vec4(a_position, 1.0);
}
