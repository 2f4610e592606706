// NaN and infinity found from a float's bits, without branches, so that loops over many values
// vectorise (an and, an add and an or per vector) and can be or-ed together.
#pragma once

#include <cstdint>
#include <cstring>

namespace mrc {

// Bit 31 is set exactly when `bits` is a NaN or an infinity: with the sign cleared such a float's
// bits are >= 0x7f800000, and adding 0x00800000 carries into bit 31 then and only then.
inline std::uint32_t nonFiniteBit31(std::uint32_t bits) { return (bits & 0x7fffffffu) + 0x00800000u; }

inline std::uint32_t nonFiniteBit31(float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    return nonFiniteBit31(bits);
}

}  // namespace mrc
