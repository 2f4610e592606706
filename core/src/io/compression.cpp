#include "mrc/io/compression.h"

#include "mrc/util/error.h"

#include <zlib.h>
#include <zstd.h>

namespace mrc::io {

bool isGzip(std::span<const std::uint8_t> bytes) { return bytes.size() >= 2 && bytes[0] == 0x1f && bytes[1] == 0x8b; }

std::vector<std::uint8_t> gunzip(std::span<const std::uint8_t> compressed, std::size_t max_output_bytes,
                                 const std::string& path, bool prefix_only) {
    z_stream stream{};
    if (inflateInit2(&stream, 15 + 32) != Z_OK)  // 32: detect gzip or zlib headers
        throw FileError(path, "cannot start the gzip decoder");
    std::vector<std::uint8_t> output;
    stream.next_in = const_cast<Bytef*>(compressed.data());
    stream.avail_in = static_cast<uInt>(std::min<std::size_t>(compressed.size(), UINT32_MAX));
    int status = Z_OK;
    while (status != Z_STREAM_END) {
        if (output.size() >= max_output_bytes) {
            inflateEnd(&stream);
            if (prefix_only) return output;
            throw FileError(path, "gzip stream decompresses to more than the " + std::to_string(max_output_bytes) +
                                      " bytes its header allows (corrupt or a decompression bomb)",
                            FileLocation::atByte(stream.total_in));
        }
        const std::size_t chunk = std::min<std::size_t>(max_output_bytes - output.size(), 1 << 20);
        const std::size_t before = output.size();
        output.resize(before + chunk);
        stream.next_out = output.data() + before;
        stream.avail_out = static_cast<uInt>(chunk);
        status = inflate(&stream, Z_NO_FLUSH);
        output.resize(before + (chunk - stream.avail_out));
        if (status == Z_BUF_ERROR && stream.avail_in == 0) {
            inflateEnd(&stream);
            throw FileError(path, "gzip stream ends early (truncated file)", FileLocation::atByte(compressed.size()));
        }
        if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
            const std::string message = stream.msg ? stream.msg : "unknown error";
            const auto offset = stream.total_in;
            inflateEnd(&stream);
            throw FileError(path, "corrupt gzip stream: " + message, FileLocation::atByte(offset));
        }
    }
    inflateEnd(&stream);
    return output;
}

std::vector<std::uint8_t> zstdDecompress(std::span<const std::uint8_t> compressed, std::size_t expected_bytes,
                                         const std::string& path, std::uint64_t stream_offset) {
    const unsigned long long declared = ZSTD_getFrameContentSize(compressed.data(), compressed.size());
    if (declared == ZSTD_CONTENTSIZE_ERROR)
        throw FileError(path, "not a ZSTD frame", FileLocation::atByte(stream_offset));
    if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != expected_bytes)
        throw FileError(path, "ZSTD frame holds " + std::to_string(declared) + " bytes, the table of contents says " +
                                  std::to_string(expected_bytes),
                        FileLocation::atByte(stream_offset));
    std::vector<std::uint8_t> output(expected_bytes);
    const std::size_t result = ZSTD_decompress(output.data(), output.size(), compressed.data(), compressed.size());
    if (ZSTD_isError(result))
        throw FileError(path, std::string("corrupt ZSTD stream: ") + ZSTD_getErrorName(result),
                        FileLocation::atByte(stream_offset));
    if (result != expected_bytes)
        throw FileError(path, "ZSTD stream decompresses to " + std::to_string(result) + " bytes, expected " +
                                  std::to_string(expected_bytes),
                        FileLocation::atByte(stream_offset));
    return output;
}

std::vector<std::uint8_t> gzip(std::span<const std::uint8_t> data, int level) {
    z_stream stream{};
    if (deflateInit2(&stream, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw Error("cannot start the gzip encoder");
    std::vector<std::uint8_t> output(deflateBound(&stream, static_cast<uLong>(data.size())) + 32);
    stream.next_in = const_cast<Bytef*>(data.data());
    stream.avail_in = static_cast<uInt>(data.size());
    stream.next_out = output.data();
    stream.avail_out = static_cast<uInt>(output.size());
    const int status = deflate(&stream, Z_FINISH);
    deflateEnd(&stream);
    if (status != Z_STREAM_END) throw Error("gzip compression failed");
    output.resize(stream.total_out);
    return output;
}

std::vector<std::uint8_t> zstdCompress(std::span<const std::uint8_t> data, int level) {
    std::vector<std::uint8_t> output(ZSTD_compressBound(data.size()));
    const std::size_t size = ZSTD_compress(output.data(), output.size(), data.data(), data.size(), level);
    if (ZSTD_isError(size)) throw Error(std::string("ZSTD compression failed: ") + ZSTD_getErrorName(size));
    output.resize(size);
    return output;
}

}  // namespace mrc::io
