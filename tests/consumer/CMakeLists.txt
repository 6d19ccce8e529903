# A project outside rbfnav that uses the installed package, as a library
# user would, one program per library target (scripts/test.sh builds and
# runs them against `cmake --install`).
cmake_minimum_required(VERSION 3.25)
project(rbfnav_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(rbfnav 0.1 REQUIRED)
add_executable(consumer_engine consumer_engine.cpp)
target_link_libraries(consumer_engine PRIVATE rbfnav::engine)
add_executable(consumer_experiments consumer_experiments.cpp)
target_link_libraries(consumer_experiments PRIVATE rbfnav::experiments)
add_executable(consumer_figures consumer_figures.cpp)
target_link_libraries(consumer_figures PRIVATE rbfnav::figures)
