#include "mrc/cli/cli.h"

#include <iostream>

int main(int argc, char** argv) { return mrc::cli::run(argc, argv, std::cout, std::cerr); }
