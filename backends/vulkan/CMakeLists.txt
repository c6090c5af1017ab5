# postfx::vulkan — the Vulkan backend: a postfx::Device on Vulkan 1.1 core
# (classic render passes, no extensions required of a host device). Headless
# mode creates its own instance/device (validation layer on request); host mode
# borrows the application's objects. See include/postfx/vulkan/vulkan_device.hpp.
# Compiled once, packaged static (this build) and shared (installed):
# cmake/LibraryVariants.cmake. Its public header includes <vulkan/vulkan.h>,
# so Vulkan::Vulkan is a public dependency of both.
add_library(postfx_vulkan_objects OBJECT
  src/vulkan_result.cpp
  src/vulkan_formats.cpp
  src/vulkan_memory.cpp
  src/vulkan_instance.cpp
  src/vulkan_device.cpp
  src/vulkan_textures.cpp
  src/vulkan_pipelines.cpp
  src/vulkan_passes.cpp
)
target_include_directories(postfx_vulkan_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/core/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(postfx_vulkan_objects PRIVATE Vulkan::Vulkan)
postfx_objects(postfx_vulkan_objects)

add_library(postfx_vulkan STATIC $<TARGET_OBJECTS:postfx_vulkan_objects>)
add_library(postfx::vulkan ALIAS postfx_vulkan)
target_include_directories(postfx_vulkan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(postfx_vulkan PUBLIC postfx::core Vulkan::Vulkan)

if(POSTFX_BUILD_SHARED)
  add_library(postfx_vulkan_shared SHARED $<TARGET_OBJECTS:postfx_vulkan_objects>)
  target_include_directories(postfx_vulkan_shared
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(postfx_vulkan_shared PUBLIC postfx_core_shared Vulkan::Vulkan)
  postfx_shared_variant(postfx_vulkan_shared vulkan)
endif()
