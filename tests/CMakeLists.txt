include(GoogleTest)

# rbfnav_add_test(name): builds name_test.cpp into an executable linked to the
# engine and GoogleTest, and registers its tests with ctest.
function(rbfnav_add_test name)
  add_executable(${name}_test ${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE rbfnav::engine GTest::gtest_main rbfnav_warnings ${ARGN})
  target_compile_definitions(${name}_test PRIVATE
    RBFNAV_TEST_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
    RBFNAV_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    RBFNAV_SHARED_MAPS_DIR="${RBFNAV_SHARED_MAPS_DIR}")
  if(RBFNAV_SANITIZE)
    target_compile_definitions(${name}_test PRIVATE RBFNAV_TEST_SANITIZED=1)
  endif()
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60)
endfunction()

rbfnav_add_test(gaussian_sums)
rbfnav_add_test(geometry)
rbfnav_add_test(text_map)
rbfnav_add_test(spatial_index)
rbfnav_add_test(prbf_network)
rbfnav_add_test(options)
rbfnav_add_test(td_update)
rbfnav_add_test(learner)
rbfnav_add_test(candidate_search TBB::tbb)
if(RBFNAV_BUILD_APPS)
  rbfnav_add_test(cli nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_test PRIVATE RBFNAV_BINARY="$<TARGET_FILE:rbfnav>")
  add_dependencies(cli_test rbfnav)
  rbfnav_add_test(sweep)
  target_compile_definitions(sweep_test PRIVATE RBFNAV_BINARY="$<TARGET_FILE:rbfnav>")
  add_dependencies(sweep_test rbfnav)
endif()
rbfnav_add_test(grid_world)
rbfnav_add_test(map_files PNG::PNG)
rbfnav_add_test(shortest_path TBB::tbb)
rbfnav_add_test(potential_field)
rbfnav_add_test(pruning)
