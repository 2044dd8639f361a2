# A project that uses an installed boomrt: find_package, link the targets, done.
#   cmake -S examples -B build/example -DCMAKE_PREFIX_PATH=<boomrt install prefix>
#   cmake --build build/example
#   build/example/boom_report <prefix>/share/boomrt/config/f450_boom.toml
cmake_minimum_required(VERSION 3.20)
project(boomrt_example LANGUAGES CXX)

find_package(boomrt 0.1 CONFIG REQUIRED)

add_executable(boom_report boom_report.cpp)
target_link_libraries(boom_report PRIVATE boomrt::core boomrt::machine_file)
