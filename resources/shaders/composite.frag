// Reconstruction and revealed layers through the mask (after common.glsl), premultiplied:
// out = reconstruction · (1 − α) + revealed · α, with the depth of whichever layer dominates,
// blended over the framebuffer; where neither layer drew, the framebuffer is left as it was.
uniform sampler2D u_reconstruction;
uniform sampler2D u_reconstruction_depth;
uniform sampler2D u_revealed;
uniform sampler2D u_revealed_depth;
uniform sampler2D u_mask;
layout(location = 0) out vec4 out_colour;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float alpha = clamp(texelFetch(u_mask, p, 0).r, 0.0, 1.0);
    out_colour = texelFetch(u_reconstruction, p, 0) * (1.0 - alpha) + texelFetch(u_revealed, p, 0) * alpha;
    if (out_colour.a <= 0.0) discard;
    gl_FragDepth = alpha > 0.5 ? texelFetch(u_revealed_depth, p, 0).r : texelFetch(u_reconstruction_depth, p, 0).r;
}
