#include "mrc/cli/cli.h"
#include "mrc/util/allocator_tuning.h"

#include <iostream>

int main(int argc, char** argv) {
    mrc::keepLargeAllocationsInTheHeap();  // image evaluation: see the header
    return mrc::cli::run(argc, argv, std::cout, std::cerr);
}
