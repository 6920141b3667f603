# A project outside pixsrp that uses an installed pixsrp through find_package.
cmake_minimum_required(VERSION 3.22)
project(pixsrp_consumer LANGUAGES CXX)
find_package(pixsrp 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pixsrp::pixsrp)

# The evaluation library on its own, as an orbit-determination code links it.
add_executable(eval_consumer eval_main.cpp)
target_link_libraries(eval_consumer PRIVATE pixsrp::eval)
