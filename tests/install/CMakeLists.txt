# --- The installed package (docs/install.md), label "install" -----------------
# install.symbols.<lib>: what each shared library exports (check_exports.cmake).
# install.prefix: `cmake --install` into a fresh prefix under this build
#   folder and the layout check (install_prefix.cmake); the fixture of:
# install.find_package: a CMake project using find_package(postfx) and
#   postfx::vulkan, with its own Vulkan instance and device;
# install.pkg_config: a program built with pkg-config's flags for postfx-gl,
#   with its own OSMesa context.
# Both consumers run the built-in monochrome and check the pixels.
set(install_test_dir ${CMAKE_CURRENT_BINARY_DIR}/install_test)
set(install_prefix ${install_test_dir}/prefix)
find_program(POSTFX_NM nm REQUIRED)
find_program(POSTFX_READELF readelf REQUIRED)
set(soname_suffix so.${POSTFX_SOVERSION})

# Public names each library must export; internal ones it must hide (each
# defined in the static archive of the same objects).
set(core_public "postfx::Chain::insert(|postfx::Chain::apply(|postfx::Registry::withBuiltins()|postfx::Error::describe|postfx::NullDevice::NullDevice(|postfx::checkPipelineDesc(|postfx::parseParamText|typeinfo for postfx::Device")
set(core_hidden "postfx::compileShader(|postfx::reflectShader(|postfx::planProgram(|postfx::Executor::|postfx::builtinInclude(|postfx::Chain::resolvePosition(|postfx::Registry::loadFile(")
set(core_archives "$<TARGET_FILE:postfx_core_base>|$<TARGET_FILE:postfx_core>")
set(gl_public "postfx::gl::createDevice(|postfx::gl::GlDevice::importTexture(|postfx::gl::GlDevice::nativeTexture(|vtable for postfx::gl::GlDevice")
set(gl_hidden "postfx::gl::loadGlFunctions(|postfx::gl::patchForGl(|postfx::gl::DrawStateGuard::|postfx::gl::GlDevice::Impl::|postfx::gl::GlDevice::GlDevice(")
set(gl_archives "$<TARGET_FILE:postfx_gl>")
set(vulkan_public "postfx::vulkan::createDevice(|postfx::vulkan::createHeadlessDevice(|postfx::vulkan::VulkanDevice::beginFrame(|postfx::vulkan::VulkanDevice::importImage(|vtable for postfx::vulkan::VulkanDevice")
set(vulkan_hidden "postfx::vulkan::detail::State::|postfx::vulkan::VulkanDevice::VulkanDevice(")
set(vulkan_archives "$<TARGET_FILE:postfx_vulkan>")

set(installed_libraries core)
set(header_dirs ${PROJECT_SOURCE_DIR}/core/include)
if(POSTFX_BUILD_GL)
  list(APPEND installed_libraries gl)
  list(APPEND header_dirs ${PROJECT_SOURCE_DIR}/backends/gl/include)
endif()
if(POSTFX_BUILD_VULKAN)
  list(APPEND installed_libraries vulkan)
  list(APPEND header_dirs ${PROJECT_SOURCE_DIR}/backends/vulkan/include)
endif()
foreach(lib IN LISTS installed_libraries)
  add_test(NAME install.symbols.${lib}
    COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:postfx_${lib}_shared> -DSONAME=libpostfx_${lib}.${soname_suffix}
      "-DARCHIVES=${${lib}_archives}" "-DPUBLIC=${${lib}_public}" "-DHIDDEN=${${lib}_hidden}"
      -DNM=${POSTFX_NM} -DREADELF=${POSTFX_READELF} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
  set_tests_properties(install.symbols.${lib} PROPERTIES LABELS "install")
endforeach()

string(REPLACE ";" "|" header_dirs_arg "${header_dirs}")
add_test(NAME install.prefix
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${install_prefix} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    "-DHEADER_DIRS=${header_dirs_arg}" "-DLIBRARIES=${installed_libraries}" -DCXX=${CMAKE_CXX_COMPILER}
    -DSOVERSION=${POSTFX_SOVERSION} -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(install.prefix PROPERTIES LABELS "install" FIXTURES_SETUP postfx_installed TIMEOUT 120)

if(POSTFX_BUILD_VULKAN)
  add_test(NAME install.find_package
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/find_package
      ${install_test_dir}/find_package --build-generator ${CMAKE_GENERATOR}
      --build-makeprogram ${CMAKE_MAKE_PROGRAM}
      --build-options -DCMAKE_PREFIX_PATH=${install_prefix} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
        -DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
      --test-command ${install_test_dir}/find_package/postfx_vulkan_consumer)
  set_tests_properties(install.find_package PROPERTIES LABELS "install" FIXTURES_REQUIRED postfx_installed
    TIMEOUT 120 ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()
if(POSTFX_BUILD_GL)
  add_test(NAME install.pkg_config
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pkg_config/build_and_run.sh ${CMAKE_CXX_COMPILER}
      ${install_prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig ${install_test_dir}/pkg_config)
  set_tests_properties(install.pkg_config PROPERTIES LABELS "install" FIXTURES_REQUIRED postfx_installed
    TIMEOUT 120 ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()
