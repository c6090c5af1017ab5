# postfx::support — what the CLI, the demo and the tests share beyond the
# library: image files (PNG, Radiance .hdr) and the project's generated images.
add_library(postfx_support STATIC src/image_io.cpp src/radiance_hdr.cpp src/png16_writer.cpp src/atomic_file.cpp
            src/test_images.cpp src/effect_spec.cpp src/effect_spec_insert.cpp)
add_library(postfx::support ALIAS postfx_support)
target_include_directories(postfx_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(postfx_support PUBLIC postfx::core PRIVATE postfx::core_internal PkgConfig::STB)
postfx_warnings(postfx_support)

# postfx::gl_osmesa — the headless OSMesa GL 4.5 context (OsmesaContext), the
# only target that links libOSMesa; postfx::gl itself never does.
if(POSTFX_BUILD_GL)
  add_library(postfx_gl_osmesa STATIC src/headless/osmesa_context.cpp)
  add_library(postfx::gl_osmesa ALIAS postfx_gl_osmesa)
  target_include_directories(postfx_gl_osmesa PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(postfx_gl_osmesa PUBLIC postfx::gl PRIVATE PkgConfig::OSMESA)
  postfx_warnings(postfx_gl_osmesa)
endif()

# postfx::headless — devices without a window for the CLI, the benchmarks and
# the tests: one factory over the backends this build has (headless.hpp).
add_library(postfx_headless STATIC src/headless/headless.cpp)
add_library(postfx::headless ALIAS postfx_headless)
target_include_directories(postfx_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(postfx_headless PUBLIC postfx::core)
if(POSTFX_BUILD_GL)
  target_link_libraries(postfx_headless PRIVATE postfx::gl_osmesa)
  target_compile_definitions(postfx_headless PRIVATE POSTFX_HAVE_GL=1)
endif()
if(POSTFX_BUILD_VULKAN)
  target_link_libraries(postfx_headless PRIVATE postfx::vulkan)
  target_compile_definitions(postfx_headless PRIVATE POSTFX_HAVE_VULKAN=1)
endif()
postfx_warnings(postfx_headless)
