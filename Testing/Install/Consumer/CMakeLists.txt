# A C++ user's project against an installed LaplaceBeltrami (TestInstall.py configures it with
# CMAKE_PREFIX_PATH set to the install prefix only).
cmake_minimum_required(VERSION 3.16)
project(LaplaceBeltramiConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(LaplaceBeltrami 0.1 REQUIRED)
message(STATUS "LaplaceBeltrami_DIR=${LaplaceBeltrami_DIR}")
message(STATUS "LaplaceBeltrami_PLUGIN=${LaplaceBeltrami_PLUGIN}")
message(STATUS "LaplaceBeltrami_PYTHONPATH=${LaplaceBeltrami_PYTHONPATH}")
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE LaplaceBeltrami::Filters)
