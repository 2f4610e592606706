// Cut-away amount where the mask mesh covers the image (after common.glsl): mirrors
// render::maskAlpha. Blended with MAX, so overlapping faces (a hemisphere's front and back) agree.
in vec2 v_uv;
uniform sampler2D u_mask_texture;
uniform int u_has_texture;
uniform float u_lambda;
layout(location = 0) out vec4 out_alpha;

void main() {
    float t = u_has_texture != 0 ? texture(u_mask_texture, v_uv).r : 1.0;
    out_alpha = vec4((1.0 - u_lambda) * t + u_lambda * (1.0 - t), 0.0, 0.0, 0.0);
}
