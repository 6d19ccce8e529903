add_executable(rbfnav
  rbfnav_main.cpp
  experiment_flags.cpp
  interrupt.cpp
  train_command.cpp
  eval_command.cpp
  params_command.cpp
  bench_map_command.cpp
  sweep_command.cpp
  render_command.cpp
  map_search_policy.cpp
  mpi_support.cpp)
target_compile_definitions(rbfnav PRIVATE
  RBFNAV_DEFAULT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
  RBFNAV_DEFAULT_SHARED_MAPS_DIR="${RBFNAV_SHARED_MAPS_DIR}")
target_link_libraries(rbfnav PRIVATE rbfnav::experiments rbfnav::figures CLI11::CLI11 nlohmann_json::nlohmann_json rbfnav_warnings)
if(RBFNAV_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(rbfnav PRIVATE MPI::MPI_CXX)
  target_compile_definitions(rbfnav PRIVATE RBFNAV_WITH_MPI=1)
endif()
