# generated from codegen/templates/c/CMakeLists.txt.j2, do not edit
# Static and shared library planar3, and the example program planar3_example.
cmake_minimum_required(VERSION 3.10)
project(planar3 LANGUAGES C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(planar3_SOURCES planar3.c planar3_api.c planar3_concurrent.c)

add_library(planar3_static STATIC ${planar3_SOURCES})
add_library(planar3_shared SHARED ${planar3_SOURCES})
foreach(target planar3_static planar3_shared)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME planar3 POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  if(UNIX)
    target_link_libraries(${target} PUBLIC m)
  endif()
endforeach()

add_executable(planar3_example example.c)
target_link_libraries(planar3_example PRIVATE planar3_static)
