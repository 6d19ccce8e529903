# Three libraries, one per layer a user may want (engine/README.md):
#   rbfnav::engine       base, world, network, learning, scoring;
#   rbfnav::experiments  experiment files, runs, sweeps, models (yaml-cpp, JSON);
#   rbfnav::figures      PNG and SVG figures of runs and sweeps (cairo).
# Each is static; every one keeps its private headers under src/.
add_library(rbfnav_engine STATIC
  src/base/atomic_file.cpp
  src/base/csv_format.cpp
  src/base/geometry.cpp
  src/base/rng.cpp
  src/base/summary_statistics.cpp
  src/base/yaml_input.cpp
  src/learning/candidate_search.cpp
  src/learning/dyna_planner.cpp
  src/learning/learner.cpp
  src/learning/navigation_environment.cpp
  src/learning/options.cpp
  src/learning/prioritized_replay.cpp
  src/learning/replay_memory.cpp
  src/learning/parameters.cpp
  src/learning/robot.cpp
  src/learning/scan_schedule.cpp
  src/learning/sensed_graph_planner.cpp
  src/learning/start_curriculum.cpp
  src/learning/td_update.cpp
  src/network/kdtree_index.cpp
  src/network/lattice_index.cpp
  src/network/neuron_layout.cpp
  src/network/prbf_network.cpp
  src/network/truncation.cpp
  src/scoring/dstar_lite.cpp
  src/scoring/dstar_lite_robot.cpp
  src/scoring/evaluation.cpp
  src/scoring/potential_field.cpp
  src/world/grid_world.cpp
  src/world/map_loader.cpp
  src/world/map_options.cpp
  src/world/movingai_map.cpp
  src/world/occupancy_image.cpp
  src/world/range_sensor.cpp
  src/world/ros_map.cpp
  src/world/shortest_path.cpp
  src/world/text_map.cpp
  src/world/vector_world.cpp
  src/world/world.cpp)
add_library(rbfnav::engine ALIAS rbfnav_engine)
target_include_directories(rbfnav_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # the private headers: "base/checksum.hpp", ...
target_link_libraries(rbfnav_engine
  PUBLIC rbfnav::kernels
  PRIVATE rbfnav_warnings nanoflann::nanoflann TBB::tbb yaml-cpp PNG::PNG)  # yaml-cpp: ROS map files
set_target_properties(rbfnav_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Experiments: the files of runs, sweeps and models, and the sweeps' threads.
add_library(rbfnav_experiments STATIC
  src/experiment/evaluation_files.cpp
  src/experiment/experiment.cpp
  src/experiment/experiment_config.cpp
  src/experiment/json_input.cpp
  src/experiment/model_io.cpp
  src/experiment/run_outputs.cpp
  src/experiment/sweep.cpp
  src/experiment/sweep_config.cpp
  src/experiment/yaml_parameters.cpp)
add_library(rbfnav::experiments ALIAS rbfnav_experiments)
target_include_directories(rbfnav_experiments PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rbfnav_experiments
  PUBLIC rbfnav::engine
  PRIVATE rbfnav_warnings nlohmann_json::nlohmann_json TBB::tbb yaml-cpp)
set_target_properties(rbfnav_experiments PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Figures (PNG and SVG through cairo) of the runs and sweeps that
# experiments write.
add_library(rbfnav_figures STATIC
  src/figures/learning_curves_figure.cpp
  src/figures/plot_canvas.cpp
  src/figures/run_figures.cpp)
add_library(rbfnav::figures ALIAS rbfnav_figures)
target_include_directories(rbfnav_figures PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rbfnav_figures
  PUBLIC rbfnav::experiments
  PRIVATE rbfnav_warnings PkgConfig::CAIRO)
set_target_properties(rbfnav_figures PROPERTIES POSITION_INDEPENDENT_CODE ON)
