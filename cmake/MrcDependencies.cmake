# Third-party dependencies, all from Debian 12 packages.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)  # the study database
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)  # OpenGL and EGL function loading for core/render
find_package(assimp 5.2 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco dnn freetype)  # freetype: charts in any language
find_path(MRC_LZF_INCLUDE_DIR lzf.h PATH_SUFFIXES liblzf REQUIRED)
find_library(MRC_LZF_LIBRARY lzf REQUIRED)

# PCL: never through PCL's own CMake package config, which pulls in VTK::GUISupportQt, links Qt 5 and breaks
# the Qt 6 build. We locate headers and the non-visualisation libraries ourselves.
find_path(MRC_PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 pcl-1.12 REQUIRED)
add_library(mrc_pcl INTERFACE)
target_include_directories(mrc_pcl SYSTEM INTERFACE ${MRC_PCL_INCLUDE_DIR})
foreach(component common features registration search kdtree filters octree sample_consensus)
  find_library(MRC_PCL_${component}_LIBRARY NAMES pcl_${component} REQUIRED)
  target_link_libraries(mrc_pcl INTERFACE ${MRC_PCL_${component}_LIBRARY})
endforeach()
target_link_libraries(mrc_pcl INTERFACE Eigen3::Eigen)
add_library(MRC::PCL ALIAS mrc_pcl)
