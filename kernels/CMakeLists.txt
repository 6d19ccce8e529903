find_package(hwy REQUIRED)

add_library(rbfnav_kernels STATIC
  src/gaussian_sums_scalar.cpp
  src/gaussian_sums_simd.cpp
  src/lattice_gaussian_sums_scalar.cpp
  src/lattice_gaussian_sums_simd.cpp)
add_library(rbfnav::kernels ALIAS rbfnav_kernels)
target_include_directories(rbfnav_kernels
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # for HWY_TARGET_INCLUDE
# Highway compiles every target itself (foreach_target.h): no -march flags here.
target_link_libraries(rbfnav_kernels PRIVATE rbfnav_warnings hwy::hwy)
set_target_properties(rbfnav_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
