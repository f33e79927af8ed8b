# An outside project using an installed soft9 through find_package.
cmake_minimum_required(VERSION 3.20)
project(soft9_find_package_check CXX)
find_package(soft9 REQUIRED)
add_executable(clear_readback_find_package ${SOFT9_SOURCE_DIR}/tests/c_api/clear_readback.cpp)
target_link_libraries(clear_readback_find_package PRIVATE soft9::soft9)
set_target_properties(clear_readback_find_package PROPERTIES BUILD_RPATH "${soft9_DIR}/../..")
