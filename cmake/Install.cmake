# `cmake --install <build> [--prefix <dir>]` (docs/install.md): the shared
# libraries, the public headers, a CMake package (find_package(postfx):
# postfx::core, postfx::gl, postfx::vulkan) and pkg-config files
# (postfx-core, postfx-gl, postfx-vulkan). Every installed file locates the
# others relative to itself, so the prefix may be chosen at install time.
# Not installed: core/internal, support/, the tools, the static archives.
include(CMakePackageConfigHelpers)

set(POSTFX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/postfx)
set(POSTFX_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- Libraries and public headers ----------------------------------------------
set(postfx_installed core)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/postfx DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
if(POSTFX_BUILD_GL)
  list(APPEND postfx_installed gl)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/backends/gl/include/postfx DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
endif()
if(POSTFX_BUILD_VULKAN)
  list(APPEND postfx_installed vulkan)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/backends/vulkan/include/postfx DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
endif()
list(TRANSFORM postfx_installed APPEND _shared OUTPUT_VARIABLE postfx_installed_targets)
list(TRANSFORM postfx_installed_targets PREPEND postfx_)
install(TARGETS ${postfx_installed_targets} EXPORT postfxTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# --- CMake package -----------------------------------------------------------------
install(EXPORT postfxTargets NAMESPACE postfx:: DESTINATION ${POSTFX_CMAKE_DIR} FILE postfxTargets.cmake)
set(POSTFX_CONFIG_NEEDS_VULKAN ${POSTFX_BUILD_VULKAN})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/postfxConfig.cmake.in
  ${PROJECT_BINARY_DIR}/install/postfxConfig.cmake INSTALL_DESTINATION ${POSTFX_CMAKE_DIR})
# 0.x: a minor release may break the ABI (LibraryVariants.cmake), so a
# request for 0.1 accepts 0.1.z only; from 1.0 on, the same major version.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(postfx_compatibility SameMinorVersion)
else()
  set(postfx_compatibility SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/install/postfxConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${postfx_compatibility})
install(FILES ${PROJECT_BINARY_DIR}/install/postfxConfig.cmake ${PROJECT_BINARY_DIR}/install/postfxConfigVersion.cmake
        DESTINATION ${POSTFX_CMAKE_DIR})

# --- pkg-config -----------------------------------------------------------------
# The prefix is found from the .pc file's own folder (${pcfiledir}).
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  message(FATAL_ERROR "postfx: CMAKE_INSTALL_LIBDIR and CMAKE_INSTALL_INCLUDEDIR must be relative to the prefix "
                      "(the installed files locate each other relative to themselves)")
endif()
file(RELATIVE_PATH POSTFX_PC_PREFIX_FROM_PCFILEDIR /prefix/${POSTFX_PKGCONFIG_DIR} /prefix)
string(REGEX REPLACE "/$" "" POSTFX_PC_PREFIX_FROM_PCFILEDIR "${POSTFX_PC_PREFIX_FROM_PCFILEDIR}")
# postfx_pkg_config(<name> <description> <requires>)
function(postfx_pkg_config name description requires)
  set(PC_NAME postfx-${name})
  set(PC_DESCRIPTION "${description}")
  set(PC_REQUIRES "${requires}")
  set(PC_LIBRARY postfx_${name})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/postfx.pc.in ${PROJECT_BINARY_DIR}/install/postfx-${name}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/install/postfx-${name}.pc DESTINATION ${POSTFX_PKGCONFIG_DIR})
endfunction()
postfx_pkg_config(core "postfx: post-processing effects (core: registry, chain, built-in effects)" "")
if(POSTFX_BUILD_GL)
  postfx_pkg_config(gl "postfx: the OpenGL 4.5 backend (the host brings the context)" "postfx-core = ${PROJECT_VERSION}")
endif()
if(POSTFX_BUILD_VULKAN)
  postfx_pkg_config(vulkan "postfx: the Vulkan 1.1 backend" "postfx-core = ${PROJECT_VERSION}, vulkan")
endif()
