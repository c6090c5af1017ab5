# The postfx command-line tool: apply a chain to an image file on either
# backend, list the effects.
add_executable(postfx main.cpp cli_args.cpp headless_device.cpp)
target_link_libraries(postfx PRIVATE postfx::core postfx::support)
if(POSTFX_BUILD_GL)
  target_link_libraries(postfx PRIVATE postfx::gl)
  target_compile_definitions(postfx PRIVATE POSTFX_HAVE_GL=1)
endif()
if(POSTFX_BUILD_VULKAN)
  target_link_libraries(postfx PRIVATE postfx::vulkan)
  target_compile_definitions(postfx PRIVATE POSTFX_HAVE_VULKAN=1)
endif()
postfx_warnings(postfx)
