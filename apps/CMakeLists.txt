add_executable(rbfnav
  rbfnav_main.cpp
  experiment_flags.cpp
  train_command.cpp
  eval_command.cpp
  params_command.cpp
  bench_map_command.cpp
  sweep_command.cpp)
target_link_libraries(rbfnav PRIVATE rbfnav::engine CLI11::CLI11 nlohmann_json::nlohmann_json rbfnav_warnings)
