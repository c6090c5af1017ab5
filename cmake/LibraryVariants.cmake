# Each postfx library is compiled once, as an OBJECT library, and packaged
# twice from those objects (no second compile):
#   STATIC  postfx::core / postfx::gl / postfx::vulkan inside this build: the
#           tests, tools and demo link it, and may reach internal symbols
#           (postfx::core_internal) that the shared library hides;
#   SHARED  libpostfx_core.so / libpostfx_gl.so / libpostfx_vulkan.so, what
#           `cmake --install` installs and exports as postfx::core, ::gl,
#           ::vulkan. Nothing in this build links it (no executable may see
#           both copies); the install tests consume it from an install prefix.
# Both come from the same position-independent objects compiled with hidden
# visibility: only declarations marked POSTFX_*_API (postfx/export.hpp) are
# exported from the shared libraries.

# ABI version. postfx is 0.x: a minor release may change the ABI (the public
# classes keep private members in the headers), so the SONAME carries
# major.minor until 1.0 and the major version from then on.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(POSTFX_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(POSTFX_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()

# postfx_objects(<target>): the compile settings of a library's objects.
function(postfx_objects target)
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden       # -fvisibility=hidden
    VISIBILITY_INLINES_HIDDEN ON)      # -fvisibility-inlines-hidden
  postfx_warnings(${target})
endfunction()

# postfx_shared_variant(<target> <name>): makes the SHARED target <target>
# the installable libpostfx_<name>.so (exported as postfx::<name>), written
# to <build>/lib so it never sits beside the static archive of that name.
function(postfx_shared_variant target name)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME postfx_${name}
    EXPORT_NAME ${name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${POSTFX_SOVERSION}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
    # The backends find libpostfx_core beside them wherever the prefix is.
    INSTALL_RPATH "$ORIGIN")
  # The static glslang, SPIRV-Tools and SPIRV-Cross linked in stay private
  # (no symbol of theirs exported), and every reference must resolve now.
  target_link_options(${target} PRIVATE LINKER:--exclude-libs,ALL LINKER:--no-undefined)
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()
