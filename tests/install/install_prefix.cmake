# Script mode (tests/install/CMakeLists.txt), the fixture of the consumer
# tests: `cmake --install BUILD --prefix PREFIX` into a fresh PREFIX, then
# checks what was installed:
# - include/ holds exactly the public headers (HEADER_DIRS: the source
#   folders whose postfx*/ headers are public), none of core/internal or
#   support/, and they compile together with only PREFIX/include on the path;
# - the three libraries, their SONAME links, the CMake package and the
#   pkg-config files are there, and no static archive.
cmake_minimum_required(VERSION 3.25)  # script mode: today's policies (IN_LIST)
foreach(var BUILD PREFIX LIBDIR HEADER_DIRS CXX SOVERSION VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_prefix: -D${var}= missing")
  endif()
endforeach()
string(REPLACE "|" ";" HEADER_DIRS "${HEADER_DIRS}")

file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install_prefix: cmake --install failed (are the shared libraries built?):\n${out}${err}")
endif()

set(problems "")
# Public headers: installed exactly.
set(expected_headers "")
foreach(dir IN LISTS HEADER_DIRS)
  file(GLOB_RECURSE headers RELATIVE ${dir} ${dir}/*.hpp)
  list(APPEND expected_headers ${headers})
endforeach()
file(GLOB_RECURSE installed_headers RELATIVE ${PREFIX}/include ${PREFIX}/include/*)
list(SORT expected_headers)
list(SORT installed_headers)
foreach(h IN LISTS expected_headers)
  if(NOT h IN_LIST installed_headers)
    string(APPEND problems "  public header not installed: include/${h}\n")
  endif()
endforeach()
foreach(h IN LISTS installed_headers)
  if(NOT h IN_LIST expected_headers)
    string(APPEND problems "  installed but not a public header: include/${h}\n")
  endif()
endforeach()

set(expected_files
  ${LIBDIR}/cmake/postfx/postfxConfig.cmake ${LIBDIR}/cmake/postfx/postfxConfigVersion.cmake
  ${LIBDIR}/cmake/postfx/postfxTargets.cmake)
foreach(lib IN LISTS LIBRARIES)
  list(APPEND expected_files ${LIBDIR}/libpostfx_${lib}.so ${LIBDIR}/libpostfx_${lib}.so.${SOVERSION}
       ${LIBDIR}/libpostfx_${lib}.so.${VERSION} ${LIBDIR}/pkgconfig/postfx-${lib}.pc)
endforeach()
foreach(f IN LISTS expected_files)
  if(NOT EXISTS ${PREFIX}/${f})
    string(APPEND problems "  not installed: ${f}\n")
  endif()
endforeach()
file(GLOB_RECURSE archives ${PREFIX}/*.a)
if(archives)
  string(APPEND problems "  static archives installed: ${archives}\n")
endif()
if(problems)
  message(FATAL_ERROR "install_prefix: ${PREFIX}\n${problems}")
endif()

# Every installed header, together, with nothing of the source tree on the path.
set(all_headers ${PREFIX}/all_headers.cpp)
set(text "")
foreach(h IN LISTS installed_headers)
  string(APPEND text "#include \"${h}\"\n")
endforeach()
file(WRITE ${all_headers} "${text}")
execute_process(COMMAND ${CXX} -std=c++20 -fsyntax-only -Wall -Wextra -Werror -I${PREFIX}/include ${all_headers}
  RESULT_VARIABLE rc ERROR_VARIABLE err)
file(REMOVE ${all_headers})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install_prefix: the installed headers do not compile on their own:\n${err}")
endif()
list(LENGTH installed_headers n)
message(STATUS "install_prefix: ${PREFIX}: ${n} public headers (compile with only the prefix's include/), "
               "libraries ${LIBRARIES} with SONAME links, CMake package, pkg-config files")
