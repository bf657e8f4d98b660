# Static library paper_2dof from the generated sources.
#   cmake -S . -B build && cmake --build build
#   cmake -S . -B build-m4 -DCMAKE_TOOLCHAIN_FILE=cortex-m4.cmake && cmake --build build-m4
cmake_minimum_required(VERSION 3.13)
project(paper_2dof C)

add_library(paper_2dof STATIC paper_2dof_controller.c paper_2dof_model.c)
target_include_directories(paper_2dof PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(paper_2dof PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(paper_2dof PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
if(NOT CMAKE_CROSSCOMPILING)
  target_link_libraries(paper_2dof PUBLIC m)
  add_executable(paper_2dof_example example_main.c)
  target_link_libraries(paper_2dof_example PRIVATE paper_2dof)
endif()
