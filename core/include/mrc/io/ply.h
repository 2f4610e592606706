// PLY (Stanford polygon format) parsing shared by every PLY flavour we read: point clouds, INRIA /
// Nerfstudio 3DGS files, PlayCanvas compressed PLY. Properties are found by name, never by a fixed
// struct layout; values are converted to the destination type while they are scattered, in one
// pass over the records.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mrc {
class MappedFile;
}

namespace mrc::ply {

enum class Encoding { Ascii, BinaryLittleEndian, BinaryBigEndian };
enum class Type : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
std::size_t sizeOf(Type type);
const char* toString(Type type);  // PLY spelling: char, uchar, short, ... float, double

struct Property {
    std::string name;
    Type type = Type::Float32;       // the value type (of list items, for lists)
    bool is_list = false;
    Type list_count_type = Type::UInt8;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;

    int findProperty(std::string_view property_name) const;  // -1 when absent
    bool hasFixedSize() const;                                 // no list properties
    std::size_t recordBytes() const;                           // binary size of one record (fixed size only)
    std::size_t propertyOffset(int property_index) const;      // byte offset in a record (fixed size only)
};

struct Header {
    Encoding encoding = Encoding::BinaryLittleEndian;
    std::vector<Element> elements;
    std::vector<std::string> comments;
    std::vector<std::string> obj_info;
    std::size_t data_offset = 0;  // first byte after end_header's line

    int findElement(std::string_view element_name) const;  // -1 when absent
};

// Parses the header at the start of `bytes`. Throws FileError (naming `path` and the line) for a
// missing magic, unknown format or type, malformed lines, or a header without end_header.
Header parseHeader(std::span<const std::uint8_t> bytes, const std::string& path);

// Where one property's values go: `destination` is written at index i * stride for record i,
// converted to `destination_type` (Float32, UInt8 or UInt32; conversion is a plain C cast).
struct Target {
    int property = -1;
    void* destination = nullptr;
    Type destination_type = Type::Float32;
    std::size_t stride = 1;  // in destination elements
};

// A block of rows x columns consecutive float properties (first_property, first_property + 1, ...)
// stored transposed: property r * columns + c goes to destination[i * stride + c * rows + r]. This
// is how INRIA PLY's channel-major f_rest_* become the model's coefficient-major SH.
struct TransposedBlock {
    int first_property = -1;
    int rows = 0, columns = 0;
    float* destination = nullptr;
    std::size_t stride = 0;  // floats per record
};

class Reader {
public:
    // Parses and checks the header: every element must fit in what the file holds, so a hostile
    // count is refused before anything is allocated.
    Reader(std::span<const std::uint8_t> bytes, std::string path);
    // The same over a mapped file: large binary elements with fixed-size records are then read
    // in chunks into one reused buffer (MappedFile::readAt) instead of through the mapping, whose
    // page faults cost several times the parse on a virtual machine (1 M SH3 splats: io::load
    // 125-148 ms through the mapping). The file must outlive the reader.
    explicit Reader(const MappedFile& file);

    const Header& header() const { return header_; }
    const std::string& path() const { return path_; }

    // Reads all records of an element into the targets (properties without a target are skipped).
    // Throws FileError naming the element index and byte offset (binary) or line (ASCII) on a
    // truncated or malformed record.
    // `after_records`, when set, is called for consecutive ranges of records once their values are
    // stored (concurrently for different ranges), so a caller can post-process them while they
    // are in cache. `blocks_finite` is true when the reader saw every value of the transposed
    // blocks in the range and none was NaN or infinite (false: not known), so a check for such
    // values can skip them.
    using RecordsDone = std::function<void(std::uint64_t first, std::uint64_t last, bool blocks_finite)>;
    void read(int element_index, std::span<const Target> targets, std::span<const TransposedBlock> blocks = {},
              const RecordsDone& after_records = {}) const;
    // True when `block` can be read as one: its properties exist, are consecutive float32 and the
    // file is binary little-endian (otherwise read its properties as single targets).
    bool canReadBlock(int element_index, const TransposedBlock& block) const;

    // Reads a list property (e.g. face vertex_indices) as a flat array plus one offset per record
    // (offsets.size() == count + 1). Scalar properties of that element are skipped.
    void readList(int element_index, int property_index, std::vector<std::uint32_t>& values,
                  std::vector<std::uint64_t>& offsets) const;

private:
    std::size_t elementStart(int element_index) const;  // byte offset of the element's first record
    std::size_t skipElement(int element_index, std::size_t position) const;

    std::span<const std::uint8_t> bytes_;
    std::string path_;
    Header header_;
    const MappedFile* file_ = nullptr;  // set: big elements are read from it in chunks
    mutable std::vector<std::size_t> element_starts_;  // cached, filled as elements are located
};

// Binary PLY writing: the header and then records, little-endian.
std::string writeHeader(const Header& header);

}  // namespace mrc::ply
