// GPU depth sort, step 2 (after common.glsl): one bitonic merge stage (k, j) over (key, index)
// pairs. Ties are broken by index, so the order equals the CPU's stable radix sort.
layout(local_size_x = 256) in;
layout(std430, binding = 5) buffer Keys { uint keys[]; };
layout(std430, binding = 2) buffer Order { uint order[]; };
uniform uint u_k;
uniform uint u_j;
uniform uint u_padded;

bool before(uint key_a, uint index_a, uint key_b, uint index_b) {
    return key_a < key_b || (key_a == key_b && index_a < index_b);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_padded) return;
    uint l = i ^ u_j;
    if (l <= i) return;
    uint ki = keys[i], kl = keys[l], oi = order[i], ol = order[l];
    bool ascending = (i & u_k) == 0u;
    bool swap = ascending ? before(kl, ol, ki, oi) : before(ki, oi, kl, ol);
    if (swap) {
        keys[i] = kl;
        keys[l] = ki;
        order[i] = ol;
        order[l] = oi;
    }
}
