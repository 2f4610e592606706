// libFuzzer entry point for one target, chosen at compile time with -DMRC_FUZZ_TARGET=name.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return mrc::fuzz::MRC_FUZZ_TARGET(data, size);
}
