# postfx::vulkan — the Vulkan backend: a postfx::Device on Vulkan 1.1 core
# (classic render passes, no extensions required of a host device). Headless
# mode creates its own instance/device (validation layer on request); host mode
# borrows the application's objects. See include/postfx/vulkan/vulkan_device.hpp.
add_library(postfx_vulkan STATIC
  src/vulkan_result.cpp
  src/vulkan_formats.cpp
  src/vulkan_memory.cpp
  src/vulkan_instance.cpp
  src/vulkan_device.cpp
  src/vulkan_textures.cpp
  src/vulkan_pipelines.cpp
  src/vulkan_passes.cpp
)
add_library(postfx::vulkan ALIAS postfx_vulkan)
target_include_directories(postfx_vulkan
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(postfx_vulkan PUBLIC postfx::core Vulkan::Vulkan)
postfx_warnings(postfx_vulkan)
