# One libFuzzer executable per reader (reader_fuzzer.cpp), built when
# RBFNAV_FUZZ is on (clang; the whole build then carries ASan, UBSan and
# libFuzzer's coverage). scripts/fuzz.sh runs them.
set(RBFNAV_FUZZ_TARGETS
    text_map movingai_map scenario ros_map image experiment sweep model checkpoint run_outputs)
foreach(target IN LISTS RBFNAV_FUZZ_TARGETS)
  add_executable(fuzz_${target} reader_fuzzer.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE RBFNAV_FUZZ_TARGET="${target}"
                             RBFNAV_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE rbfnav::figures rbfnav_warnings)
endforeach()
