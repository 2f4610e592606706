// GPU depth sort, step 1 (after common.glsl): back-to-front keys of every splat for the centre
// eye (mirrors render::backToFrontKey), padded to a power of two with keys that sort last.
layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Splats { uvec4 splat_data[]; };  // 3 per splat, mean first (float bits)
layout(std430, binding = 5) writeonly buffer Keys { uint keys[]; };
layout(std430, binding = 2) writeonly buffer Order { uint order[]; };
uniform vec4 u_depth_row;  // row 2 of the centre eye's model-view: eye z = dot(row, (mean, 1))
uniform uint u_count;
uniform uint u_padded;
const float kNearDepth = 0.01;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_padded) return;
    uint key = 0xFFFFFFFFu;
    if (i < u_count) {
        float depth = -dot(u_depth_row, vec4(uintBitsToFloat(splat_data[3u * i].xyz), 1.0));
        if (depth > kNearDepth) key = ~floatBitsToUint(depth) & 0x7FFFFFFFu;
    }
    keys[i] = key;
    order[i] = i;
}
