# postfx::gl — the OpenGL 4.5 core backend of postfx::Device.
# GL entry points come from the host's getProcAddress (no libGL link, no
# OSMesa: the headless context is postfx::gl_osmesa in support/); SPIRV-Cross
# reflects the shared SPIR-V and, on the GLSL path, turns it into GLSL 450.
# Compiled once, packaged static (this build) and shared (installed):
# cmake/LibraryVariants.cmake.
add_library(postfx_gl_objects OBJECT
  src/gl_functions.cpp
  src/gl_device.cpp
  src/gl_debug.cpp
  src/gl_textures.cpp
  src/gl_spirv.cpp
  src/gl_programs.cpp
  src/gl_passes.cpp
  src/gl_state_guard.cpp
)
set(POSTFX_GL_PRIVATE_DEPS spirv-cross-glsl spirv-cross-core)
target_include_directories(postfx_gl_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/core/include ${CMAKE_CURRENT_SOURCE_DIR}/src ${POSTFX_GLCOREARB_DIR})
target_link_libraries(postfx_gl_objects PRIVATE ${POSTFX_GL_PRIVATE_DEPS})
postfx_objects(postfx_gl_objects)

add_library(postfx_gl STATIC $<TARGET_OBJECTS:postfx_gl_objects>)
add_library(postfx::gl ALIAS postfx_gl)
target_include_directories(postfx_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(postfx_gl PUBLIC postfx::core PRIVATE ${POSTFX_GL_PRIVATE_DEPS})

if(POSTFX_BUILD_SHARED)
  add_library(postfx_gl_shared SHARED $<TARGET_OBJECTS:postfx_gl_objects>)
  target_include_directories(postfx_gl_shared
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(postfx_gl_shared PUBLIC postfx_core_shared PRIVATE ${POSTFX_GL_PRIVATE_DEPS})
  postfx_shared_variant(postfx_gl_shared gl)
endif()
