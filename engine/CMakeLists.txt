add_library(rbfnav_engine STATIC
  src/base/atomic_file.cpp
  src/base/csv_format.cpp
  src/base/geometry.cpp
  src/base/rng.cpp
  src/base/summary_statistics.cpp
  src/base/yaml_input.cpp
  src/experiment/experiment.cpp
  src/experiment/experiment_config.cpp
  src/experiment/json_input.cpp
  src/experiment/model_io.cpp
  src/experiment/parameters.cpp
  src/experiment/run_outputs.cpp
  src/experiment/sweep.cpp
  src/experiment/sweep_config.cpp
  src/experiment/yaml_parameters.cpp
  src/learning/candidate_search.cpp
  src/learning/dyna_planner.cpp
  src/learning/learner.cpp
  src/learning/options.cpp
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
  PRIVATE rbfnav_warnings nanoflann::nanoflann nlohmann_json::nlohmann_json TBB::tbb yaml-cpp PNG::PNG)
target_compile_definitions(rbfnav_engine PRIVATE
  RBFNAV_DEFAULT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
  RBFNAV_DEFAULT_SHARED_MAPS_DIR="${RBFNAV_SHARED_MAPS_DIR}")
set_target_properties(rbfnav_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Figures (PNG and SVG through cairo): a library of its own, so that linking
# the engine does not pull in cairo.
add_library(rbfnav_figures STATIC
  src/figures/learning_curves_figure.cpp
  src/figures/plot_canvas.cpp
  src/figures/run_figures.cpp)
add_library(rbfnav::figures ALIAS rbfnav_figures)
target_include_directories(rbfnav_figures PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rbfnav_figures
  PUBLIC rbfnav::engine
  PRIVATE rbfnav_warnings PkgConfig::CAIRO)
set_target_properties(rbfnav_figures PROPERTIES POSITION_INDEPENDENT_CODE ON)
