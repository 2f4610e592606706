#include "mrc/util/atomic_file.h"
#include "mrc/util/bytes.h"
#include "mrc/util/error.h"
#include "mrc/util/hash.h"
#include "mrc/util/large_array.h"
#include "mrc/util/mapped_file.h"
#include "mrc/util/random.h"
#include "test_helpers.h"

#include <algorithm>
#include <vector>

using namespace mrc;

TEST(Util, ContentHashIsStableAndDistinguishes) {
    const std::uint8_t a[] = {1, 2, 3};
    const std::uint8_t b[] = {1, 2, 4};
    EXPECT_EQ(contentHash(a), contentHash(a));
    EXPECT_NE(contentHash(a), contentHash(b));
    EXPECT_EQ(contentHash(a).rfind("xxh3-128:", 0), 0u);
    EXPECT_EQ(contentHash(a).size(), 9u + 32u);
}

TEST(Util, AtomicWriteReplacesOrLeavesTheOldFile) {
    const std::string path = test::tempDir("atomic") + "/project.json";
    writeFileAtomically(path, [](std::ostream& out) { out << "first"; });
    EXPECT_THROW(writeFileAtomically(path,
                                     [](std::ostream& out) {
                                         out << "half";
                                         throw Error("interrupted");
                                     }),
                 Error);
    const MappedFile file(path);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(file.data()), file.size()), "first");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()), {}), 1);
}

TEST(Util, MappedFileErrors) {
    EXPECT_THROW(MappedFile("/nonexistent/x"), FileError);
    EXPECT_THROW(MappedFile(test::tempDir("mapped")), FileError);
    const std::string empty = test::tempDir("mapped_empty") + "/e";
    test::writeText(empty, "");
    EXPECT_EQ(MappedFile(empty).size(), 0u);
}

TEST(Util, RandomIsReproducibleAndRoughlyNormal) {
    // SplitMix64's published sequence for seed 1234567 (Vigna's reference implementation).
    Random a(1234567);
    for (const std::uint64_t expected : {6457827717110365317ull, 3203168211198807973ull, 9817491932198370423ull,
                                         4593380528125082431ull, 16408922859458223821ull})
        EXPECT_EQ(a.next(), expected);
    Random r(1);
    double sum = 0, sum2 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const double x = r.normal();
        sum += x;
        sum2 += x * x;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.03);
    EXPECT_NEAR(sum2 / n, 1.0, 0.05);
}

TEST(Util, FileErrorFormatsPlace) {
    const FileError e("a.ply", "bad", FileLocation::atElement("vertex", 3));
    EXPECT_STREQ(e.what(), "a.ply: vertex 3: bad");
    EXPECT_STREQ(FileError("b.ply", "worse").what(), "b.ply: worse");
}

TEST(Util, FloatToHalfRoundsToNearestEvenAndRoundTrips) {
    EXPECT_EQ(floatToHalf(0.0f), 0x0000);
    EXPECT_EQ(floatToHalf(-0.0f), 0x8000);
    EXPECT_EQ(floatToHalf(1.0f), 0x3c00);
    EXPECT_EQ(floatToHalf(-2.0f), 0xc000);
    EXPECT_EQ(floatToHalf(65504.0f), 0x7bff);             // the largest half
    EXPECT_EQ(floatToHalf(1e6f), 0x7c00);                 // overflow: +inf
    EXPECT_EQ(floatToHalf(5.9604645e-8f), 0x0001);        // the smallest subnormal
    EXPECT_EQ(floatToHalf(1.0f + 1.0f / 2048.0f), 0x3c00);  // halfway: to even (down)
    EXPECT_EQ(floatToHalf(1.0f + 3.0f / 2048.0f), 0x3c02);  // halfway: to even (up)
    EXPECT_NE(floatToHalf(std::nanf("")) & 0x3ff, 0);
    // Every finite half survives half -> float -> half.
    for (std::uint32_t h = 0; h < 0x10000; ++h) {
        if (((h >> 10) & 0x1f) == 0x1f) continue;  // inf and NaN
        ASSERT_EQ(floatToHalf(halfToFloat(static_cast<std::uint16_t>(h))), h) << h;
    }
}

TEST(Util, LargeArraysAreZeroFilledOutsideASkipScope) {
    for (const std::size_t n : {std::size_t(1000), std::size_t(3) << 20}) {  // below and above the huge-page threshold
        const std::uint32_t* dirty_block = nullptr;
        {
            LargeArray<std::uint32_t> dirty(n, 0xdeadbeefu);  // leaves its pages dirty for the next allocation
            dirty_block = dirty.data();
        }
        LargeArray<std::uint32_t> fresh(n);
        if (n * sizeof(std::uint32_t) >= HugePageAllocator<std::uint32_t>::kThresholdBytes && largeBlockRetentionLimitBytes() > 0) {
            EXPECT_EQ(fresh.data(), dirty_block) << "the dirty block was retained and reused";
        }
        EXPECT_EQ(std::count(fresh.begin(), fresh.end(), 0u), static_cast<std::ptrdiff_t>(n));
        {
            const SkipZeroFillScope skip;
            LargeArray<std::vector<int>> objects(4);  // not trivial: still constructed
            EXPECT_TRUE(objects[3].empty());
        }
        fresh.assign(n, 5u);
        fresh.resize(2 * n);  // the scope has ended: zeros again
        EXPECT_EQ(fresh[2 * n - 1], 0u);
        EXPECT_EQ(fresh[n - 1], 5u);
    }
}

TEST(Util, FreedLargeBlocksServeTheNextOfTheirSizeAndNeverAddToAPeak) {
    constexpr std::size_t MiB = std::size_t(1) << 20;
    const LargeBlockRetentionScope limit(64 * MiB);
    void* a = allocateLargeBlock(5 * MiB);  // rounded to 6 MiB
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a) % kLargeBlockAlignmentBytes, 0u);
    freeLargeBlock(a, 5 * MiB);
    EXPECT_EQ(retainedLargeBlockBytes(), 6 * MiB);
    void* again = allocateLargeBlock(6 * MiB);  // the same rounded size
    EXPECT_EQ(again, a);
    EXPECT_EQ(retainedLargeBlockBytes(), 0u);
    static_cast<char*>(again)[6 * MiB - 1] = 1;  // all of it is usable
    freeLargeBlock(again, 6 * MiB);

    // A size nothing retained fits: every retained block goes back before it is allocated.
    void* other = allocateLargeBlock(10 * MiB);
    EXPECT_EQ(retainedLargeBlockBytes(), 0u);
    freeLargeBlock(other, 10 * MiB);
    EXPECT_EQ(retainedLargeBlockBytes(), 10 * MiB);
    releaseRetainedLargeBlocks();
    EXPECT_EQ(retainedLargeBlockBytes(), 0u);
}

TEST(Util, RetainedLargeBlocksStayUnderTheLimit) {
    constexpr std::size_t MiB = std::size_t(1) << 20;
    {
        const LargeBlockRetentionScope limit(16 * MiB);
        void* blocks[3] = {allocateLargeBlock(8 * MiB), allocateLargeBlock(8 * MiB), allocateLargeBlock(8 * MiB)};
        for (void* block : blocks) freeLargeBlock(block, 8 * MiB);
        EXPECT_EQ(retainedLargeBlockBytes(), 16 * MiB);  // the oldest went back
        EXPECT_EQ(allocateLargeBlock(8 * MiB), blocks[2]);  // the newest is reused first
        freeLargeBlock(blocks[2], 8 * MiB);
        void* too_large = allocateLargeBlock(32 * MiB);
        freeLargeBlock(too_large, 32 * MiB);
        EXPECT_EQ(retainedLargeBlockBytes(), 0u);  // over the limit on its own: not kept
    }
    {
        const LargeBlockRetentionScope off(0);
        void* block = allocateLargeBlock(8 * MiB);
        freeLargeBlock(block, 8 * MiB);
        EXPECT_EQ(retainedLargeBlockBytes(), 0u);
    }
}
