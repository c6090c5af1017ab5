# postfx::support — what the CLI, the demo and the tests share beyond the
# library: image files (PNG, Radiance .hdr) and the project's generated images.
add_library(postfx_support STATIC src/image_io.cpp src/radiance_hdr.cpp src/png16_writer.cpp src/atomic_file.cpp
            src/test_images.cpp src/effect_spec.cpp src/effect_spec_insert.cpp)
add_library(postfx::support ALIAS postfx_support)
target_include_directories(postfx_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(postfx_support PUBLIC postfx::core PRIVATE PkgConfig::STB)
postfx_warnings(postfx_support)
