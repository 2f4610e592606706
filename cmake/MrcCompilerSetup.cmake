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

# Nothing reads errno after maths calls or traps on floating-point exceptions. Without these two,
# every sqrt keeps a branch for a negative argument and a select between two computed values
# counts as control flow, so loops over points do not vectorise (the FPFH pair features, for
# one). Neither changes a result: no reassociation, IEEE arithmetic as before.
target_compile_options(mrc_project_options INTERFACE -fno-math-errno -fno-trapping-math)
