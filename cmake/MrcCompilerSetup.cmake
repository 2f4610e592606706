# Compiler settings shared by every project target (applied through mrc_project_options).
find_program(MRC_CCACHE ccache)
if(MRC_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${MRC_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MRC_CCACHE})
endif()

add_library(mrc_project_options INTERFACE)
target_compile_options(mrc_project_options INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(MRC_WARNINGS_AS_ERRORS)
  target_compile_options(mrc_project_options INTERFACE -Werror)
endif()

