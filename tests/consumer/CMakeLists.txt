# A project outside rbfnav that uses the installed package, as a library
# user would (scripts/test.sh builds and runs it against `cmake --install`).
cmake_minimum_required(VERSION 3.25)
project(rbfnav_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(rbfnav 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE rbfnav::engine rbfnav::figures)
