# A project of a ccbn user: find the installed package, link ccbn::core.
cmake_minimum_required(VERSION 3.20)
project(ccbn_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ccbn REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ccbn::core)
