# A project outside postfx that uses the installed package (tests/install):
# configured with CMAKE_PREFIX_PATH=<the test prefix>.
cmake_minimum_required(VERSION 3.25)
project(postfx_vulkan_consumer LANGUAGES CXX)

find_package(postfx 0.1 REQUIRED COMPONENTS vulkan)
# What the package must and must not give.
get_target_property(type postfx::vulkan TYPE)
if(NOT type STREQUAL "SHARED_LIBRARY")
  message(FATAL_ERROR "postfx::vulkan is a ${type}, expected the shared library")
endif()
foreach(internal postfx::core_internal postfx::support postfx::headless postfx::gl_osmesa)
  if(TARGET ${internal})
    message(FATAL_ERROR "the installed package exports ${internal}, which is internal to postfx's build")
  endif()
endforeach()

add_executable(postfx_vulkan_consumer vulkan_consumer.cpp)
target_link_libraries(postfx_vulkan_consumer PRIVATE postfx::vulkan)
