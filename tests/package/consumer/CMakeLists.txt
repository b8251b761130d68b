# A program outside hvsa's build, against the installed package only.
cmake_minimum_required(VERSION 3.20)
project(hvsa_consumer LANGUAGES CXX)
find_package(hvsa 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hvsa::hvsa hvsa::step)
