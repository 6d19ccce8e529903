add_library(rbfnav_engine STATIC
  src/atomic_file.cpp
  src/candidate_search.cpp
  src/dyna_planner.cpp
  src/sensed_graph_planner.cpp
  src/scan_schedule.cpp
  src/evaluation.cpp
  src/experiment.cpp
  src/experiment_config.cpp
  src/geometry.cpp
  src/grid_world.cpp
  src/kdtree_index.cpp
  src/lattice_index.cpp
  src/learner.cpp
  src/map_loader.cpp
  src/model_io.cpp
  src/movingai_map.cpp
  src/occupancy_image.cpp
  src/neuron_layout.cpp
  src/options.cpp
  src/parameters.cpp
  src/potential_field.cpp
  src/dstar_lite.cpp
  src/dstar_lite_robot.cpp
  src/prbf_network.cpp
  src/range_sensor.cpp
  src/rng.cpp
  src/run_outputs.cpp
  src/ros_map.cpp
  src/shortest_path.cpp
  src/start_curriculum.cpp
  src/summary_statistics.cpp
  src/sweep.cpp
  src/sweep_config.cpp
  src/td_update.cpp
  src/text_format.cpp
  src/text_map.cpp
  src/truncation.cpp
  src/vector_world.cpp
  src/world.cpp
  src/json_input.cpp
  src/yaml_input.cpp)
add_library(rbfnav::engine ALIAS rbfnav_engine)
target_include_directories(rbfnav_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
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
  src/learning_curves_figure.cpp
  src/plot_canvas.cpp
  src/run_figures.cpp)
add_library(rbfnav::figures ALIAS rbfnav_figures)
target_link_libraries(rbfnav_figures
  PUBLIC rbfnav::engine
  PRIVATE rbfnav_warnings PkgConfig::CAIRO)
set_target_properties(rbfnav_figures PROPERTIES POSITION_INDEPENDENT_CODE ON)
