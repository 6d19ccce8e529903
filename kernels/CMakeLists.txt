add_library(rbfnav_kernels STATIC
  src/gaussian_sums_scalar.cpp)
add_library(rbfnav::kernels ALIAS rbfnav_kernels)
target_include_directories(rbfnav_kernels PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rbfnav_kernels PRIVATE rbfnav_warnings)
set_target_properties(rbfnav_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
