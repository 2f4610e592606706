#include "mrc/io/ply.h"

#include "mrc/util/error.h"
#include "mrc/util/float_bits.h"
#include "mrc/util/large_array.h"
#include "mrc/util/mapped_file.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>

namespace mrc::ply {

namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 20;

struct TypeName {
    const char* name;
    Type type;
};
constexpr TypeName kTypeNames[] = {
    {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},   {"uint8", Type::UInt8},
    {"short", Type::Int16},   {"int16", Type::Int16},     {"ushort", Type::UInt16}, {"uint16", Type::UInt16},
    {"int", Type::Int32},     {"int32", Type::Int32},     {"uint", Type::UInt32},   {"uint32", Type::UInt32},
    {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64},
};

bool parseType(std::string_view word, Type& type) {
    for (const auto& entry : kTypeNames)
        if (word == entry.name) {
            type = entry.type;
            return true;
        }
    return false;
}

std::vector<std::string_view> splitWords(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        if (j > i) words.push_back(line.substr(i, j - i));
        i = j;
    }
    return words;
}

template <typename T>
T loadRaw(const std::uint8_t* p, bool swap) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    if (swap) {
        if constexpr (sizeof(T) == 2) {
            std::uint16_t u;
            std::memcpy(&u, &value, 2);
            u = __builtin_bswap16(u);
            std::memcpy(&value, &u, 2);
        } else if constexpr (sizeof(T) == 4) {
            std::uint32_t u;
            std::memcpy(&u, &value, 4);
            u = __builtin_bswap32(u);
            std::memcpy(&value, &u, 4);
        } else if constexpr (sizeof(T) == 8) {
            std::uint64_t u;
            std::memcpy(&u, &value, 8);
            u = __builtin_bswap64(u);
            std::memcpy(&value, &u, 8);
        }
    }
    return value;
}

double loadValue(const std::uint8_t* p, Type type, bool swap) {
    switch (type) {
        case Type::Int8: return static_cast<std::int8_t>(*p);
        case Type::UInt8: return *p;
        case Type::Int16: return loadRaw<std::int16_t>(p, swap);
        case Type::UInt16: return loadRaw<std::uint16_t>(p, swap);
        case Type::Int32: return loadRaw<std::int32_t>(p, swap);
        case Type::UInt32: return loadRaw<std::uint32_t>(p, swap);
        case Type::Float32: return loadRaw<float>(p, swap);
        case Type::Float64: return loadRaw<double>(p, swap);
    }
    return 0.0;
}

// Stores with saturation: a hostile file must not reach undefined float-to-integer conversions.
void storeValue(std::uint8_t* destination, Type type, double value) {
    switch (type) {
        case Type::UInt8: {
            const std::uint8_t v = !(value > 0.0) ? 0 : value >= 255.0 ? 255 : static_cast<std::uint8_t>(value);
            *destination = v;
            return;
        }
        case Type::UInt32: {
            const std::uint32_t v = !(value > 0.0)         ? 0u
                                    : value >= 4294967295.0 ? 4294967295u
                                                            : static_cast<std::uint32_t>(value);
            std::memcpy(destination, &v, 4);
            return;
        }
        default: {
            float v;
            if (std::isnan(value)) v = std::numeric_limits<float>::quiet_NaN();
            else if (value > FLT_MAX) v = std::numeric_limits<float>::infinity();
            else if (value < -FLT_MAX) v = -std::numeric_limits<float>::infinity();
            else v = static_cast<float>(value);
            std::memcpy(destination, &v, 4);
            return;
        }
    }
}

std::size_t destinationSize(Type type) { return type == Type::UInt8 ? 1 : 4; }

bool checkedMultiplyAdd(std::uint64_t a, std::uint64_t b, std::uint64_t& sum) {
    std::uint64_t product;
    if (__builtin_mul_overflow(a, b, &product)) return false;
    return !__builtin_add_overflow(sum, product, &sum);
}

// Token stream over ASCII PLY data; tracks the line for error messages.
class AsciiCursor {
public:
    AsciiCursor(std::span<const std::uint8_t> bytes, std::size_t position, std::uint64_t line, const std::string& path)
        : bytes_(bytes), position_(position), line_(line), path_(path) {}

    std::string_view next(const Element& element, std::uint64_t index) {
        while (position_ < bytes_.size()) {
            const char c = static_cast<char>(bytes_[position_]);
            if (c == '\n') ++line_;
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
            ++position_;
        }
        if (position_ >= bytes_.size())
            throw FileError(path_, "file ends inside " + element.name + " " + std::to_string(index) + " (truncated?)",
                            FileLocation::atLine(line_));
        const std::size_t start = position_;
        while (position_ < bytes_.size()) {
            const char c = static_cast<char>(bytes_[position_]);
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') break;
            ++position_;
        }
        return {reinterpret_cast<const char*>(bytes_.data()) + start, position_ - start};
    }

    double number(const Element& element, std::uint64_t index) {
        const std::string_view token = next(element, index);
        double value = 0.0;
        const char* end = token.data() + token.size();
        auto [ptr, ec] = std::from_chars(token.data(), end, value);
        if (ec == std::errc::result_out_of_range) {
            value = token.front() == '-' ? -HUGE_VAL : HUGE_VAL;  // keep going; finite checks report it
        } else if (ec != std::errc() || ptr != end) {
            throw FileError(path_, "'" + std::string(token.substr(0, 40)) + "' is not a number in " + element.name + " " +
                                       std::to_string(index),
                            FileLocation::atLine(line_));
        }
        return value;
    }

    std::size_t position() const { return position_; }
    std::uint64_t line() const { return line_; }

private:
    std::span<const std::uint8_t> bytes_;
    std::size_t position_;
    std::uint64_t line_;
    const std::string& path_;
};

// Lines of the header counted from 1; data starts on the line after end_header.
std::uint64_t lineOfOffset(std::span<const std::uint8_t> bytes, std::size_t offset) {
    return 1 + static_cast<std::uint64_t>(std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

}  // namespace

std::size_t sizeOf(Type type) {
    switch (type) {
        case Type::Int8:
        case Type::UInt8: return 1;
        case Type::Int16:
        case Type::UInt16: return 2;
        case Type::Int32:
        case Type::UInt32:
        case Type::Float32: return 4;
        case Type::Float64: return 8;
    }
    return 0;
}

const char* toString(Type type) {
    switch (type) {
        case Type::Int8: return "char";
        case Type::UInt8: return "uchar";
        case Type::Int16: return "short";
        case Type::UInt16: return "ushort";
        case Type::Int32: return "int";
        case Type::UInt32: return "uint";
        case Type::Float32: return "float";
        case Type::Float64: return "double";
    }
    return "?";
}

int Element::findProperty(std::string_view property_name) const {
    for (std::size_t i = 0; i < properties.size(); ++i)
        if (properties[i].name == property_name) return static_cast<int>(i);
    return -1;
}

bool Element::hasFixedSize() const {
    return std::none_of(properties.begin(), properties.end(), [](const Property& p) { return p.is_list; });
}

std::size_t Element::recordBytes() const {
    std::size_t bytes = 0;
    for (const auto& p : properties) bytes += sizeOf(p.type);
    return bytes;
}

std::size_t Element::propertyOffset(int property_index) const {
    std::size_t offset = 0;
    for (int i = 0; i < property_index; ++i) offset += sizeOf(properties[static_cast<std::size_t>(i)].type);
    return offset;
}

int Header::findElement(std::string_view element_name) const {
    for (std::size_t i = 0; i < elements.size(); ++i)
        if (elements[i].name == element_name) return static_cast<int>(i);
    return -1;
}

Header parseHeader(std::span<const std::uint8_t> bytes, const std::string& path) {
    if (bytes.size() < 4 || std::memcmp(bytes.data(), "ply", 3) != 0 || (bytes[3] != '\n' && bytes[3] != '\r'))
        throw FileError(path, "not a PLY file (no 'ply' magic)", FileLocation::atByte(0));
    Header header;
    bool have_format = false;
    std::size_t position = 0;
    std::uint64_t line_number = 0;
    const std::size_t limit = std::min(bytes.size(), kMaxHeaderBytes);
    while (true) {
        if (position >= limit)
            throw FileError(path, bytes.size() > kMaxHeaderBytes ? "header longer than 1 MiB or no end_header"
                                                                 : "header has no end_header line (truncated?)",
                            FileLocation::atLine(line_number + 1));
        const auto* begin = bytes.data() + position;
        const auto* newline = static_cast<const std::uint8_t*>(std::memchr(begin, '\n', limit - position));
        if (!newline)
            throw FileError(path, "header has no end_header line (truncated?)", FileLocation::atLine(line_number + 1));
        std::string_view line(reinterpret_cast<const char*>(begin), static_cast<std::size_t>(newline - begin));
        position = static_cast<std::size_t>(newline - bytes.data()) + 1;
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const FileLocation where = FileLocation::atLine(line_number);
        if (line_number == 1) continue;  // the magic
        const auto words = splitWords(line);
        if (words.empty()) continue;
        const std::string_view keyword = words[0];
        if (keyword == "end_header") break;
        if (keyword == "comment" || keyword == "obj_info") {
            std::string_view text = line.substr(std::min(line.size(), keyword.size() + 1));
            (keyword == "comment" ? header.comments : header.obj_info).emplace_back(text);
        } else if (keyword == "format") {
            if (words.size() < 2) throw FileError(path, "format line without a format", where);
            if (words[1] == "ascii") header.encoding = Encoding::Ascii;
            else if (words[1] == "binary_little_endian") header.encoding = Encoding::BinaryLittleEndian;
            else if (words[1] == "binary_big_endian") header.encoding = Encoding::BinaryBigEndian;
            else throw FileError(path, "unknown PLY format '" + std::string(words[1]) + "'", where);
            have_format = true;
        } else if (keyword == "element") {
            if (words.size() != 3) throw FileError(path, "element line needs a name and a count", where);
            Element element;
            element.name = std::string(words[1]);
            auto [ptr, ec] = std::from_chars(words[2].data(), words[2].data() + words[2].size(), element.count);
            if (ec != std::errc() || ptr != words[2].data() + words[2].size())
                throw FileError(path, "element count '" + std::string(words[2]) + "' is not a non-negative integer", where);
            header.elements.push_back(std::move(element));
        } else if (keyword == "property") {
            if (header.elements.empty()) throw FileError(path, "property before any element", where);
            Property property;
            if (words.size() == 5 && words[1] == "list") {
                property.is_list = true;
                if (!parseType(words[2], property.list_count_type) || !parseType(words[3], property.type))
                    throw FileError(path, "unknown type in list property '" + std::string(words[4]) + "'", where);
                if (property.list_count_type == Type::Float32 || property.list_count_type == Type::Float64)
                    throw FileError(path, "list count type must be an integer type", where);
                property.name = std::string(words[4]);
            } else if (words.size() == 3) {
                if (!parseType(words[1], property.type))
                    throw FileError(path, "unknown property type '" + std::string(words[1]) + "'", where);
                property.name = std::string(words[2]);
            } else {
                throw FileError(path, "malformed property line '" + std::string(line.substr(0, 80)) + "'", where);
            }
            if (header.elements.back().findProperty(property.name) >= 0)
                throw FileError(path, "property '" + property.name + "' declared twice", where);
            header.elements.back().properties.push_back(std::move(property));
        } else {
            throw FileError(path, "unknown header keyword '" + std::string(keyword.substr(0, 40)) + "'", where);
        }
    }
    if (!have_format) throw FileError(path, "header has no format line", FileLocation::atLine(2));
    header.data_offset = position;
    return header;
}

Reader::Reader(const MappedFile& file) : Reader(file.bytes(), file.path()) { file_ = &file; }

Reader::Reader(std::span<const std::uint8_t> bytes, std::string path)
    : bytes_(bytes), path_(std::move(path)), header_(parseHeader(bytes_, path_)) {
    // The least each element's records can occupy; a count that needs more than the file holds is
    // hostile or truncated, and refused before anything is allocated for it.
    const std::uint64_t available = bytes_.size() - header_.data_offset;
    std::uint64_t needed = 0;
    for (const Element& element : header_.elements) {
        std::uint64_t per_record = 0;
        for (const Property& p : element.properties)
            per_record += header_.encoding == Encoding::Ascii ? 2 : sizeOf(p.is_list ? p.list_count_type : p.type);
        if (!checkedMultiplyAdd(element.count, per_record, needed) || needed > available + 1)
            throw FileError(path_,
                            "header declares " + std::to_string(element.count) + " " + element.name +
                                " records, more than the " + std::to_string(available) +
                                " bytes after the header can hold (truncated or corrupt)",
                            FileLocation::atByte(header_.data_offset));
    }
    element_starts_.push_back(header_.data_offset);
}

std::size_t Reader::skipElement(int element_index, std::size_t position) const {
    const Element& element = header_.elements[static_cast<std::size_t>(element_index)];
    if (header_.encoding == Encoding::Ascii) {
        AsciiCursor cursor(bytes_, position, lineOfOffset(bytes_, position), path_);
        for (std::uint64_t i = 0; i < element.count; ++i)
            for (const Property& p : element.properties) {
                if (!p.is_list) {
                    cursor.next(element, i);
                    continue;
                }
                const double n = cursor.number(element, i);
                if (!(n >= 0) || n > 1e9) throw FileError(path_, "bad list length", FileLocation::atLine(cursor.line()));
                for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(n); ++k) cursor.next(element, i);
            }
        return cursor.position();
    }
    if (element.hasFixedSize()) return position + element.count * element.recordBytes();
    const bool swap = header_.encoding == Encoding::BinaryBigEndian;
    for (std::uint64_t i = 0; i < element.count; ++i)
        for (const Property& p : element.properties) {
            if (!p.is_list) {
                position += sizeOf(p.type);
                continue;
            }
            if (position + sizeOf(p.list_count_type) > bytes_.size())
                throw FileError(path_, "file ends inside " + element.name + " " + std::to_string(i),
                                FileLocation::atByte(position));
            const double n = loadValue(bytes_.data() + position, p.list_count_type, swap);
            if (n < 0) throw FileError(path_, "negative list length in " + element.name + " " + std::to_string(i),
                                       FileLocation::atByte(position));
            position += sizeOf(p.list_count_type) + static_cast<std::size_t>(n) * sizeOf(p.type);
            if (position > bytes_.size())
                throw FileError(path_, "file ends inside " + element.name + " " + std::to_string(i),
                                FileLocation::atByte(bytes_.size()));
        }
    return position;
}

std::size_t Reader::elementStart(int element_index) const {
    while (element_starts_.size() <= static_cast<std::size_t>(element_index)) {
        const int previous = static_cast<int>(element_starts_.size()) - 1;
        element_starts_.push_back(skipElement(previous, element_starts_.back()));
    }
    return element_starts_[static_cast<std::size_t>(element_index)];
}

namespace {

struct CompiledTarget {
    std::size_t source_offset;
    Type source_type;
    std::uint8_t* destination;
    Type destination_type;
    std::size_t destination_stride_bytes;
    bool plain_copy;  // float32 stored as float32 without byte swapping
};

}  // namespace

namespace {

// Consecutive plain floats of a record (x y z, rot_0..3) copied to consecutive destination floats.
struct Run {
    std::size_t source_offset;
    std::uint8_t* destination;
    std::size_t stride_bytes;
    std::size_t bytes;
};

// Fixed-size copies for the usual run lengths (one to four floats) compile to plain moves; a
// memcpy call of a run-time length costs more than the copy itself. (Copying one run at a time
// over a slice of records instead was slower: 31-35 ms against 27-30 ms for 1 M SH3 splats.)
inline void copyRun(std::uint8_t* destination, const std::uint8_t* source, std::size_t bytes) {
    switch (bytes) {
        case 4: std::memcpy(destination, source, 4); break;
        case 8: std::memcpy(destination, source, 8); break;
        case 12: std::memcpy(destination, source, 12); break;
        case 16: std::memcpy(destination, source, 16); break;
        default: std::memcpy(destination, source, bytes);
    }
}

// The SH block of one record: rows x columns floats in, columns x rows out, for the usual sizes
// (3 x 3, 8, 15) known at compile time. Also ors nonFiniteBit31 of every value into `non_finite`:
// the values are in registers here, so a caller's later check need not read them again.
template <int Columns>
inline void transposeRows3(const std::uint8_t* in, float* out, std::uint32_t& non_finite) {
#if defined(__SSE2__)
    if constexpr (Columns >= 4) {
        const __m128i magnitude = _mm_set1_epi32(0x7fffffff), carry = _mm_set1_epi32(0x00800000);
        __m128i bad = _mm_setzero_si128();
        // Four columns at a time: three row vectors in, three interleaved vectors out, by two
        // unpacks and six shuffles. The last group overlaps the one before when Columns is not a
        // multiple of four. (The compiler's version of the loop below goes through the stack float
        // by float: 1 M SH3 splats, old and new alternated, 25.7-32.2 ms with it, 22.0-26.9 with this.)
        auto group = [&](int c) {
            const float* rows = reinterpret_cast<const float*>(in);  // _mm_loadu_ps: any alignment, may alias
            const __m128 a = _mm_loadu_ps(rows + c), b = _mm_loadu_ps(rows + Columns + c), d = _mm_loadu_ps(rows + 2 * Columns + c);
            for (const __m128 v : {a, b, d})  // nonFiniteBit31, four lanes at a time
                bad = _mm_or_si128(bad, _mm_add_epi32(_mm_and_si128(_mm_castps_si128(v), magnitude), carry));
            const __m128 ab_low = _mm_unpacklo_ps(a, b);   // a0 b0 a1 b1
            const __m128 ab_high = _mm_unpackhi_ps(a, b);  // a2 b2 a3 b3
            const __m128 d0_a1 = _mm_shuffle_ps(d, ab_low, _MM_SHUFFLE(2, 2, 0, 0));       // d0 d0 a1 a1
            const __m128 b1_d1 = _mm_shuffle_ps(ab_low, d, _MM_SHUFFLE(1, 1, 3, 3));       // b1 b1 d1 d1
            const __m128 d2_a3 = _mm_shuffle_ps(d, ab_high, _MM_SHUFFLE(2, 2, 2, 2));      // d2 d2 a3 a3
            const __m128 b3_d3 = _mm_shuffle_ps(ab_high, d, _MM_SHUFFLE(3, 3, 3, 3));      // b3 b3 d3 d3
            _mm_storeu_ps(out + 3 * c, _mm_shuffle_ps(ab_low, d0_a1, _MM_SHUFFLE(2, 0, 1, 0)));      // a0 b0 d0 a1
            _mm_storeu_ps(out + 3 * c + 4, _mm_shuffle_ps(b1_d1, ab_high, _MM_SHUFFLE(1, 0, 2, 0)));  // b1 d1 a2 b2
            _mm_storeu_ps(out + 3 * c + 8, _mm_shuffle_ps(d2_a3, b3_d3, _MM_SHUFFLE(2, 0, 2, 0)));    // d2 a3 b3 d3
        };
        for (int c = 0; c < Columns; c += 4) group(std::min(c, Columns - 4));
        alignas(16) std::uint32_t lanes[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(lanes), bad);
        non_finite |= lanes[0] | lanes[1] | lanes[2] | lanes[3];
        return;
    }
#endif
    float values[3 * Columns];
    std::memcpy(values, in, sizeof(values));
    for (int c = 0; c < Columns; ++c)
        for (int r = 0; r < 3; ++r) out[c * 3 + r] = values[r * Columns + c];
    for (const float v : values) non_finite |= nonFiniteBit31(v);
}

inline void transposeAny(const std::uint8_t* in, int rows, int columns, float* out, std::uint32_t& non_finite) {
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
            float value;
            std::memcpy(&value, in + 4 * (r * columns + c), 4);
            non_finite |= nonFiniteBit31(value);
            std::memcpy(&out[c * rows + r], &value, 4);
        }
}

}  // namespace

bool Reader::canReadBlock(int element_index, const TransposedBlock& block) const {
    if (header_.encoding != Encoding::BinaryLittleEndian || element_index < 0 ||
        element_index >= static_cast<int>(header_.elements.size()))
        return false;
    const Element& element = header_.elements[static_cast<std::size_t>(element_index)];
    if (!element.hasFixedSize() || block.first_property < 0 ||
        block.first_property + block.rows * block.columns > static_cast<int>(element.properties.size()))
        return false;
    for (int p = block.first_property; p < block.first_property + block.rows * block.columns; ++p)
        if (element.properties[static_cast<std::size_t>(p)].type != Type::Float32) return false;
    return true;
}

void Reader::read(int element_index, std::span<const Target> targets, std::span<const TransposedBlock> blocks,
                  const RecordsDone& after_records) const {
    for (const TransposedBlock& block : blocks)
        if (!canReadBlock(element_index, block)) throw Error("PLY reader: a transposed block does not fit this element");
    if (element_index < 0 || element_index >= static_cast<int>(header_.elements.size()))
        throw Error("PLY reader: element index out of range");
    const Element& element = header_.elements[static_cast<std::size_t>(element_index)];
    for (const Target& t : targets)
        if (t.property < 0 || t.property >= static_cast<int>(element.properties.size()) ||
            element.properties[static_cast<std::size_t>(t.property)].is_list)
            throw Error("PLY reader: target names no scalar property of element '" + element.name + "'");
    std::size_t position = elementStart(element_index);
    const bool swap = header_.encoding == Encoding::BinaryBigEndian;

    if (header_.encoding == Encoding::Ascii) {
        // Per property: which targets (usually zero or one) receive its value.
        std::vector<std::vector<const Target*>> by_property(element.properties.size());
        for (const Target& t : targets) by_property[static_cast<std::size_t>(t.property)].push_back(&t);
        AsciiCursor cursor(bytes_, position, lineOfOffset(bytes_, position), path_);
        for (std::uint64_t i = 0; i < element.count; ++i)
            for (std::size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                if (property.is_list) {
                    const double n = cursor.number(element, i);
                    if (!(n >= 0) || n > 1e9)
                        throw FileError(path_, "bad list length in " + element.name + " " + std::to_string(i),
                                        FileLocation::atLine(cursor.line()));
                    for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(n); ++k) cursor.next(element, i);
                    continue;
                }
                if (by_property[p].empty()) {
                    cursor.next(element, i);
                    continue;
                }
                const double value = cursor.number(element, i);
                for (const Target* t : by_property[p])
                    storeValue(static_cast<std::uint8_t*>(t->destination) +
                                   i * t->stride * destinationSize(t->destination_type),
                               t->destination_type, value);
            }
        if (after_records) after_records(0, element.count, false);
        return;
    }

    if (!element.hasFixedSize()) {
        // Variable-size records (lists among the properties): walk property by property.
        for (std::uint64_t i = 0; i < element.count; ++i)
            for (std::size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                const std::size_t size = sizeOf(property.is_list ? property.list_count_type : property.type);
                if (position + size > bytes_.size())
                    throw FileError(path_, "file ends inside " + element.name + " " + std::to_string(i),
                                    FileLocation::atByte(position));
                if (property.is_list) {
                    const double n = loadValue(bytes_.data() + position, property.list_count_type, swap);
                    if (n < 0) throw FileError(path_, "negative list length", FileLocation::atByte(position));
                    position += size + static_cast<std::size_t>(n) * sizeOf(property.type);
                    continue;
                }
                for (const Target& t : targets)
                    if (t.property == static_cast<int>(p))
                        storeValue(static_cast<std::uint8_t*>(t.destination) +
                                       i * t.stride * destinationSize(t.destination_type),
                                   t.destination_type, loadValue(bytes_.data() + position, property.type, swap));
                position += size;
            }
        if (after_records) after_records(0, element.count, false);
        return;
    }

    const std::size_t record = element.recordBytes();
    if (position + element.count * record > bytes_.size()) {
        const std::uint64_t complete = record ? (bytes_.size() - std::min(position, bytes_.size())) / record : 0;
        throw FileError(path_,
                        "file ends inside " + element.name + " " + std::to_string(complete) + " of " +
                            std::to_string(element.count) + " (truncated)",
                        FileLocation::atByte(position + complete * record));
    }
    std::vector<CompiledTarget> compiled;
    compiled.reserve(targets.size());
    for (const Target& t : targets) {
        const Type source_type = element.properties[static_cast<std::size_t>(t.property)].type;
        compiled.push_back({element.propertyOffset(t.property), source_type, static_cast<std::uint8_t*>(t.destination),
                            t.destination_type, t.stride * destinationSize(t.destination_type),
                            source_type == Type::Float32 && t.destination_type == Type::Float32 && !swap});
    }
    // Merge plain float copies that are consecutive in both the record and the destination (x y z
    // into means, rot_0..3 into rotations) into runs copied with one memcpy.
    std::vector<Run> runs;
    std::vector<CompiledTarget> converted;
    std::sort(compiled.begin(), compiled.end(),
              [](const CompiledTarget& a, const CompiledTarget& b) { return a.source_offset < b.source_offset; });
    for (const CompiledTarget& t : compiled) {
        if (!t.plain_copy) {
            converted.push_back(t);
            continue;
        }
        if (!runs.empty()) {
            Run& last = runs.back();
            if (last.stride_bytes == t.destination_stride_bytes && last.source_offset + last.bytes == t.source_offset &&
                last.destination + last.bytes == t.destination) {
                last.bytes += 4;
                continue;
            }
        }
        runs.push_back({t.source_offset, t.destination, t.destination_stride_bytes, 4});
    }
    struct Block {
        std::size_t source_offset;
        int rows, columns;
        float* destination;
        std::size_t stride;
    };
    std::vector<Block> transposes;
    for (const TransposedBlock& b : blocks)
        transposes.push_back({element.propertyOffset(b.first_property), b.rows, b.columns, b.destination, b.stride});

    // Records [chunk_first, ...) are at chunk_base: the mapping, or a buffer the file is read into.
    const std::uint8_t* chunk_base = bytes_.data() + position;
    std::uint64_t chunk_first = 0;
    // Returns whether every value of the transposed blocks in these records is finite.
    auto scatter = [&](std::uint64_t first, std::uint64_t last) {
        std::uint32_t non_finite = 0;
        for (std::uint64_t i = first; i < last; ++i) {
            const std::uint8_t* source = chunk_base + (i - chunk_first) * record;
            for (const Run& r : runs) copyRun(r.destination + i * r.stride_bytes, source + r.source_offset, r.bytes);
            for (const CompiledTarget& t : converted)
                storeValue(t.destination + i * t.destination_stride_bytes, t.destination_type,
                           loadValue(source + t.source_offset, t.source_type, swap));
            for (const Block& b : transposes) {
                const std::uint8_t* in = source + b.source_offset;
                float* out = b.destination + i * b.stride;
                if (b.rows == 3 && b.columns == 15) transposeRows3<15>(in, out, non_finite);  // SH degree 3
                else if (b.rows == 3 && b.columns == 8) transposeRows3<8>(in, out, non_finite);
                else if (b.rows == 3 && b.columns == 3) transposeRows3<3>(in, out, non_finite);
                else transposeAny(in, b.rows, b.columns, out, non_finite);
            }
        }
        return (non_finite >> 31) == 0;
    };
    // Records go out in cache-sized slices, each handed to `after_records` while still hot.
    constexpr std::uint64_t kSliceBytes = 64 * 1024;
    const std::uint64_t slice = std::max<std::uint64_t>(1, kSliceBytes / std::max<std::size_t>(record, 1));
    auto scatterAndFinish = [&](std::uint64_t first, std::uint64_t last) {
        for (std::uint64_t start = first; start < last; start += slice) {
            const std::uint64_t end = std::min(last, start + slice);
            const bool blocks_finite = scatter(start, end);
            if (after_records) after_records(start, end, blocks_finite);
        }
    };
    constexpr std::uint64_t kParallelGrain = 4096;
    auto scatterRange = [&](std::uint64_t first, std::uint64_t last) {
        if (last - first < 2 * kParallelGrain) {
            scatterAndFinish(first, last);
            return;
        }
        tbb::parallel_for(tbb::blocked_range<std::uint64_t>(first, last, kParallelGrain),
                          [&](const tbb::blocked_range<std::uint64_t>& range) { scatterAndFinish(range.begin(), range.end()); });
    };
    // Chunks of 8 MiB: the buffer stays warm in memory (the peak grows by 3 % of 248 MB), and
    // each chunk still splits into enough tasks for the cores.
    constexpr std::uint64_t kChunkBytes = 8u << 20, kStreamFromBytes = 2 * kChunkBytes;
    if (!file_ || element.count * record < kStreamFromBytes || record > kChunkBytes) {
        scatterRange(0, element.count);
        return;
    }
    const std::uint64_t chunk_records = kChunkBytes / record;
    // A large array: huge pages (4 faults instead of 2 000), and retained for the next load.
    LargeArray<std::uint8_t> buffer = uninitialisedArray<std::uint8_t>(chunk_records * record);
    for (std::uint64_t first = 0; first < element.count; first += chunk_records) {
        const std::uint64_t last = std::min(element.count, first + chunk_records);
        const std::uint64_t bytes = (last - first) * record;
        // Read in 1 MiB pieces on every core: pread copies from the page cache on the caller's thread.
        constexpr std::uint64_t kPiece = 1u << 20;
        tbb::parallel_for(std::uint64_t(0), (bytes + kPiece - 1) / kPiece, [&](std::uint64_t piece) {
            const std::uint64_t begin = piece * kPiece;
            file_->readAt(position + first * record + begin, buffer.data() + begin,
                          static_cast<std::size_t>(std::min(kPiece, bytes - begin)));
        });
        chunk_base = buffer.data();
        chunk_first = first;
        scatterRange(first, last);
    }
}

void Reader::readList(int element_index, int property_index, std::vector<std::uint32_t>& values,
                      std::vector<std::uint64_t>& offsets) const {
    const Element& element = header_.elements.at(static_cast<std::size_t>(element_index));
    if (property_index < 0 || property_index >= static_cast<int>(element.properties.size()) ||
        !element.properties[static_cast<std::size_t>(property_index)].is_list)
        throw Error("PLY reader: not a list property");
    values.clear();
    offsets.assign(1, 0);
    offsets.reserve(element.count + 1);
    std::size_t position = elementStart(element_index);
    const bool swap = header_.encoding == Encoding::BinaryBigEndian;
    auto checkedIndex = [&](double v, std::uint64_t i, FileLocation where) {
        if (!(v >= 0.0) || v > 4294967295.0)
            throw FileError(path_, "list value out of range in " + element.name + " " + std::to_string(i), where);
        return static_cast<std::uint32_t>(v);
    };
    if (header_.encoding == Encoding::Ascii) {
        AsciiCursor cursor(bytes_, position, lineOfOffset(bytes_, position), path_);
        for (std::uint64_t i = 0; i < element.count; ++i) {
            for (std::size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                if (!property.is_list) {
                    cursor.next(element, i);
                    continue;
                }
                const double n = cursor.number(element, i);
                if (!(n >= 0) || n > 1e9)
                    throw FileError(path_, "bad list length in " + element.name + " " + std::to_string(i),
                                    FileLocation::atLine(cursor.line()));
                for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(n); ++k) {
                    const double v = cursor.number(element, i);
                    if (static_cast<int>(p) == property_index)
                        values.push_back(checkedIndex(v, i, FileLocation::atLine(cursor.line())));
                }
            }
            offsets.push_back(values.size());
        }
        return;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
            const Property& property = element.properties[p];
            const std::size_t size = sizeOf(property.is_list ? property.list_count_type : property.type);
            if (position + size > bytes_.size())
                throw FileError(path_, "file ends inside " + element.name + " " + std::to_string(i),
                                FileLocation::atByte(position));
            if (!property.is_list) {
                position += size;
                continue;
            }
            const double n = loadValue(bytes_.data() + position, property.list_count_type, swap);
            position += size;
            if (n < 0 || position + static_cast<std::size_t>(n) * sizeOf(property.type) > bytes_.size())
                throw FileError(path_, "list in " + element.name + " " + std::to_string(i) + " runs past the end of the file",
                                FileLocation::atByte(position));
            for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
                const double v = loadValue(bytes_.data() + position, property.type, swap);
                if (static_cast<int>(p) == property_index) values.push_back(checkedIndex(v, i, FileLocation::atByte(position)));
                position += sizeOf(property.type);
            }
        }
        offsets.push_back(values.size());
    }
}

std::string writeHeader(const Header& header) {
    std::string text = "ply\nformat ";
    text += header.encoding == Encoding::Ascii                ? "ascii"
            : header.encoding == Encoding::BinaryLittleEndian ? "binary_little_endian"
                                                              : "binary_big_endian";
    text += " 1.0\n";
    for (const auto& comment : header.comments) text += "comment " + comment + "\n";
    for (const auto& info : header.obj_info) text += "obj_info " + info + "\n";
    for (const Element& element : header.elements) {
        text += "element " + element.name + " " + std::to_string(element.count) + "\n";
        for (const Property& p : element.properties) {
            if (p.is_list)
                text += std::string("property list ") + toString(p.list_count_type) + " " + toString(p.type) + " " + p.name + "\n";
            else
                text += std::string("property ") + toString(p.type) + " " + p.name + "\n";
        }
    }
    text += "end_header\n";
    return text;
}

}  // namespace mrc::ply
