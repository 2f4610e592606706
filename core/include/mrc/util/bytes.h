// Bounds-checked little-endian reading of binary file content, and IEEE half floats.
#pragma once

#include "mrc/util/error.h"

#include <cstdint>
#include <cstring>
#include <span>
#include <string>

namespace mrc {

// Reads fixed-size values from a byte span; every read past the end throws FileError naming the
// file and the offset, so a truncated file can never be read out of bounds.
class ByteReader {
public:
    ByteReader(std::span<const std::uint8_t> bytes, const std::string& path, std::uint64_t base_offset = 0)
        : bytes_(bytes), path_(path), base_offset_(base_offset) {}

    std::size_t position() const { return position_; }
    std::size_t remaining() const { return bytes_.size() - position_; }
    void seek(std::size_t position) {
        if (position > bytes_.size()) fail(position, "offset lies past the end of the data");
        position_ = position;
    }
    std::span<const std::uint8_t> take(std::size_t count, const char* what) {
        if (count > remaining())
            fail(position_, std::string("truncated: ") + what + " needs " + std::to_string(count) + " bytes, " +
                                std::to_string(remaining()) + " remain");
        auto view = bytes_.subspan(position_, count);
        position_ += count;
        return view;
    }
    template <typename T>
    T read(const char* what) {
        T value;
        std::memcpy(&value, take(sizeof(T), what).data(), sizeof(T));
        return value;  // the formats we read are little-endian, as is every platform we build for
    }
    [[noreturn]] void fail(std::size_t position, const std::string& problem) const {
        throw FileError(path_, problem, FileLocation::atByte(base_offset_ + position));
    }

private:
    std::span<const std::uint8_t> bytes_;
    const std::string& path_;
    std::uint64_t base_offset_;
    std::size_t position_ = 0;
};

inline float halfToFloat(std::uint16_t h) {
    const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
    std::uint32_t exponent = (h >> 10) & 0x1fu;
    std::uint32_t mantissa = h & 0x3ffu;
    std::uint32_t bits;
    if (exponent == 0) {
        if (mantissa == 0) {
            bits = sign;
        } else {  // subnormal: normalise
            exponent = 127 - 15 + 1;
            while (!(mantissa & 0x400u)) {
                mantissa <<= 1;
                --exponent;
            }
            bits = sign | (exponent << 23) | ((mantissa & 0x3ffu) << 13);
        }
    } else if (exponent == 0x1f) {
        bits = sign | 0x7f800000u | (mantissa << 13);
    } else {
        bits = sign | ((exponent - 15 + 127) << 23) | (mantissa << 13);
    }
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
}

// IEEE half from float, rounded to nearest even; overflow gives ±inf, NaN stays NaN.
inline std::uint16_t floatToHalf(float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    const std::uint32_t sign = (bits >> 16) & 0x8000u;
    const std::uint32_t exponent = (bits >> 23) & 0xffu;
    std::uint32_t mantissa = bits & 0x7fffffu;
    if (exponent == 0xff) return static_cast<std::uint16_t>(sign | 0x7c00u | (mantissa ? 0x200u : 0u));
    const int e = static_cast<int>(exponent) - 127 + 15;
    if (e >= 0x1f) return static_cast<std::uint16_t>(sign | 0x7c00u);
    if (e <= 0) {  // subnormal half (or zero)
        if (e < -10) return static_cast<std::uint16_t>(sign);
        mantissa |= 0x800000u;
        const int shift = 14 - e;
        std::uint32_t half = mantissa >> shift;
        const std::uint32_t rest = mantissa & ((1u << shift) - 1), halfway = 1u << (shift - 1);
        if (rest > halfway || (rest == halfway && (half & 1u))) ++half;
        return static_cast<std::uint16_t>(sign | half);
    }
    std::uint32_t half = (static_cast<std::uint32_t>(e) << 10) | (mantissa >> 13);
    const std::uint32_t rest = mantissa & 0x1fffu;
    if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;  // may carry into the exponent: correct
    return static_cast<std::uint16_t>(sign | half);
}

}  // namespace mrc
