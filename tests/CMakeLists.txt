include(GoogleTest)

# --- The tolerances every test asserts (docs/testing.md's table is rendered
# from them: postfx_tolerance_table --write, tools/tolerance_table.sh) -------
add_library(postfx_tolerances STATIC support/tolerances.cpp)
target_include_directories(postfx_tolerances PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
postfx_warnings(postfx_tolerances)
# A folder of Khronos glTF sample models (BoxAnimated, SimpleMorph,
# SimpleSkin) for the sample-model tests; empty (the default) or absent: those
# tests skip. The environment variable of the same name overrides it at run time.
set(POSTFX_SAMPLE_GLTF_DIR "" CACHE PATH "Folder of Khronos glTF sample models for the sample tests (empty: skip)")

# docs/testing.md's one bad-input table: the tests that own a kind of bad
# input write its rows into POSTFX_BAD_INPUTS_DIR (tests/support/
# bad_input_rows.hpp); each runs once as bad_inputs.<source> (excluded from its
# binary's discovered tests), and docs.bad_inputs_table joins the rows and
# compares them with the doc.
set(POSTFX_BAD_INPUTS_DIR "${CMAKE_CURRENT_BINARY_DIR}/bad_inputs")
set(POSTFX_BAD_INPUT_SOURCES "")
function(postfx_bad_input_rows source target filter label)
  add_test(NAME bad_inputs.${source} COMMAND ${target} --gtest_filter=${filter})
  set_tests_properties(bad_inputs.${source} PROPERTIES LABELS "${label}" FIXTURES_SETUP bad_input_rows
                       ENVIRONMENT "POSTFX_BAD_INPUT_ROWS=1;MESA_SHADER_CACHE_DISABLE=true")
  set(POSTFX_BAD_INPUT_SOURCES ${POSTFX_BAD_INPUT_SOURCES} ${source} PARENT_SCOPE)
endfunction()

add_executable(postfx_tolerance_table support/tolerance_table_main.cpp)
target_link_libraries(postfx_tolerance_table PRIVATE postfx_tolerances)
postfx_warnings(postfx_tolerance_table)

# --- Unit tests: no GPU --------------------------------------------------------
add_executable(postfx_unit_tests
  unit/compiler_test.cpp
  unit/effect_file_test.cpp
  unit/params_test.cpp
  unit/color_test.cpp
  unit/generators_test.cpp
  unit/generator_values_test.cpp
  reference/reference_color.cpp
  unit/registry_cache_test.cpp
  unit/chain_null_device_test.cpp
  unit/hostile_effect_files_test.cpp
  unit/path_confinement_test.cpp
  unit/bad_effect_inputs_test.cpp
  unit/tolerance_table_test.cpp
  unit/plan_test.cpp
  unit/naive_plan_test.cpp
  unit/variant_test.cpp
  unit/fault_injection_test.cpp
  support/faulty_device.cpp
  support/fault_sequence.cpp
  unit/cube_lut_test.cpp
  unit/file_param_test.cpp
  unit/fuzz_core_regressions_test.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/entry_effect.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/entry_cube.cpp
  unit/smaa_tables_test.cpp
)
target_link_libraries(postfx_unit_tests PRIVATE postfx::core postfx::core_internal postfx_tolerances GTest::gtest_main)
target_include_directories(postfx_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(postfx_unit_tests PRIVATE
  POSTFX_TEST_EFFECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/effects"
  POSTFX_TESTING_DOC="${PROJECT_SOURCE_DIR}/docs/testing.md"
  POSTFX_README="${PROJECT_SOURCE_DIR}/README.md"
  POSTFX_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/fuzz/regressions"
  POSTFX_BAD_INPUTS_DIR="${POSTFX_BAD_INPUTS_DIR}")
postfx_warnings(postfx_unit_tests)
gtest_discover_tests(postfx_unit_tests TEST_PREFIX "unit." TEST_FILTER "-BadEffectInputs.*" PROPERTIES LABELS "unit")
postfx_bad_input_rows(effect postfx_unit_tests "BadEffectInputs.*" unit)

# --- Image files and command-line parsing a user touches: no GPU --------------
# Also replays every committed fuzz regression input (fuzz/regressions/) through
# the entry point its fuzzer drives.
add_executable(postfx_support_tests unit/image_io_test.cpp unit/fuzz_regressions_test.cpp
               ${PROJECT_SOURCE_DIR}/cli/cli_args.cpp
               ${PROJECT_SOURCE_DIR}/fuzz/entry_image.cpp ${PROJECT_SOURCE_DIR}/fuzz/entry_cli_args.cpp)
target_link_libraries(postfx_support_tests PRIVATE postfx::support PkgConfig::STB GTest::gtest_main)
target_include_directories(postfx_support_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cli)
target_compile_definitions(postfx_support_tests PRIVATE
  POSTFX_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/fuzz/regressions"
  POSTFX_BAD_INPUTS_DIR="${POSTFX_BAD_INPUTS_DIR}")
postfx_warnings(postfx_support_tests)
gtest_discover_tests(postfx_support_tests TEST_PREFIX "unit." TEST_FILTER "-ImageFiles.DamagedOrMislabelledFilesAreRefused" PROPERTIES LABELS "unit")
postfx_bad_input_rows(image postfx_support_tests "ImageFiles.DamagedOrMislabelledFilesAreRefused" unit)

# --- Demo scene side (animation, deformation, cameras, frame builder): no GPU ---
if(TARGET postfx_demo_scene)
  add_executable(postfx_demo_anim_tests
    demo/animation_test.cpp
    demo/deform_test.cpp
    demo/camera_test.cpp
    demo/frame_builder_test.cpp
  )
  target_link_libraries(postfx_demo_anim_tests PRIVATE postfx_demo_scene GTest::gtest_main)
  postfx_warnings(postfx_demo_anim_tests)
  gtest_discover_tests(postfx_demo_anim_tests TEST_PREFIX "demo." PROPERTIES LABELS "unit")
endif()

# --- core knows no graphics API ------------------------------------------------
# Preprocesses every core source and public header with the include paths core
# is built with and fails if any GL, Vulkan, EGL or OSMesa header is reached.
file(GLOB_RECURSE core_files ${PROJECT_SOURCE_DIR}/core/src/*.cpp ${PROJECT_SOURCE_DIR}/core/include/*.hpp
     ${PROJECT_SOURCE_DIR}/core/internal/*.hpp)
add_test(NAME core_isolation
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
    "-DINCLUDES=${PROJECT_SOURCE_DIR}/core/include;${PROJECT_SOURCE_DIR}/core/internal;${PROJECT_SOURCE_DIR}/core/src;/usr/include/spirv_cross;${STB_INCLUDE_DIRS}"
    "-DFILES=${core_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/core_isolation.cmake)
set_tests_properties(core_isolation PROPERTIES LABELS "unit")
# The host API stands alone: every public header preprocesses with only
# core/include on the path (none reaches core/internal or core/src).
file(GLOB core_public_headers ${PROJECT_SOURCE_DIR}/core/include/postfx/*.hpp)
add_test(NAME core_public_headers
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DINCLUDES=${PROJECT_SOURCE_DIR}/core/include"
    "-DFILES=${core_public_headers}" -P ${CMAKE_CURRENT_SOURCE_DIR}/core_isolation.cmake)
set_tests_properties(core_public_headers PROPERTIES LABELS "unit")

# --- The installed package: exports, install layout, two consumers ----------
if(POSTFX_BUILD_SHARED)
  add_subdirectory(install)
endif()

# --- GPU tests: every backend, headless, debug layers on -----------------------
if(POSTFX_BUILD_GL AND POSTFX_BUILD_VULKAN)
  add_library(postfx_test_support STATIC
    support/gpu_backends.cpp
    support/compare.cpp
    support/gpu_fixture.cpp
    support/scene_run.cpp
    reference/reference_effects.cpp
    reference/reference_color.cpp
    reference/reference_blur.cpp
    reference/reference_tonemap.cpp
    reference/reference_auto_exposure.cpp
    reference/reference_bloom.cpp
    reference/reference_resample.cpp
    reference/reference_motion_blur.cpp
    reference/reference_lens.cpp)
  target_include_directories(postfx_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(postfx_test_support PRIVATE
    POSTFX_TEST_EFFECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/effects")
  target_link_libraries(postfx_test_support PUBLIC postfx::core postfx::gl postfx::vulkan postfx::support
                        postfx::core_internal postfx::headless postfx::gl_osmesa postfx_tolerances GTest::gtest
                        ${CMAKE_DL_LIBS})
  postfx_warnings(postfx_test_support)

  add_executable(postfx_gpu_tests
    gpu/effect_cases.cpp
    gpu/device_test.cpp
    gpu/effects_test.cpp
    gpu/cross_backend_test.cpp
    gpu/chain_errors_test.cpp
    gpu/plan_test.cpp
    gpu/repeat_test.cpp
    gpu/canny_test.cpp
    gpu/motion_blur_test.cpp
    gpu/matrix_param_test.cpp
    gpu/edges_depth_normal_test.cpp
    gpu/depth_of_field_test.cpp
    gpu/cartoon_test.cpp
    gpu/perturbation_test.cpp
    gpu/blur_downsample_test.cpp
    gpu/hot_reload_test.cpp
    gpu/blur_test.cpp
    gpu/blur_nonfinite_test.cpp
    gpu/tonemap_test.cpp
    gpu/auto_exposure_test.cpp
    gpu/edges_test.cpp
    gpu/host_integration_vulkan_test.cpp
    gpu/host_integration_gl_test.cpp
    gpu/bloom_test.cpp
    gpu/resample_cross_backend_test.cpp
    gpu/motion_cross_backend_test.cpp
    gpu/lens_effects_test.cpp
    gpu/lut_test.cpp
    reference/reference_lut.cpp
    gpu/fxaa_test.cpp
    reference/reference_edges.cpp
    reference/reference_canny.cpp
    reference/reference_depth_of_field.cpp
    reference/reference_cartoon.cpp
    reference/reference_perturbation.cpp
    reference/reference_fxaa.cpp
    gpu/smaa_test.cpp
    reference/reference_smaa.cpp
  )
  target_link_libraries(postfx_gpu_tests PRIVATE postfx_test_support GTest::gtest_main)
  target_compile_definitions(postfx_gpu_tests PRIVATE
    POSTFX_TEST_EFFECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/effects"
    POSTFX_GALLERY_DIR="${PROJECT_BINARY_DIR}/gallery")
  postfx_warnings(postfx_gpu_tests)
  # One ctest entry per test case, grouped and labelled by backend.
  foreach(backend vulkan glspirv glglsl)
    # Mesa's on-disk shader cache would hide compile warnings on warm runs;
    # the debug-message guards must see every compile.
    gtest_discover_tests(postfx_gpu_tests TEST_PREFIX "${backend}." TEST_FILTER "*${backend}*"
      DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${backend}" ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  endforeach()
  gtest_discover_tests(postfx_gpu_tests TEST_PREFIX "cross." TEST_FILTER "*CrossBackend*"
    DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cross" ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # Fault injection at every device call, Vulkan allocation failures, device
  # loss and GL errors (docs/architecture.md, "Failures"): its own binary.
  add_executable(postfx_fault_tests
    gpu/fault_injection_test.cpp
    gpu/device_failures_test.cpp
    support/faulty_device.cpp
    support/fault_sequence.cpp)
  target_link_libraries(postfx_fault_tests PRIVATE postfx_test_support GTest::gtest_main)
  postfx_warnings(postfx_fault_tests)
  # Mesa's shader cache stays on here: every sweep recompiles the same few
  # pipelines once per injected fault (K times), which the cache makes cheap;
  # the other GPU binaries, cache off, see every compile's warnings.
  gtest_discover_tests(postfx_fault_tests TEST_PREFIX "fault." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "vulkan;glspirv;glglsl")
  # Determinism (fresh vs disk cache, two threads, LP_NUM_THREADS 1/2/4) and
  # the threading contract: its own binary, since the thread count of
  # llvmpipe/lavapipe is fixed per process. The digest writers run once per
  # thread count; the comparison runs after all three.
  add_executable(postfx_determinism_tests gpu/determinism_test.cpp)
  target_link_libraries(postfx_determinism_tests PRIVATE postfx_test_support GTest::gtest_main)
  postfx_warnings(postfx_determinism_tests)
  gtest_discover_tests(postfx_determinism_tests TEST_PREFIX "determinism." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "vulkan;glspirv;glglsl" ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  set(_digests "${CMAKE_CURRENT_BINARY_DIR}/determinism")
  foreach(threads 1 2 4)
    add_test(NAME determinism.digests_lp${threads}
      COMMAND postfx_determinism_tests --gtest_filter=Determinism.WriteDigests)
    set_tests_properties(determinism.digests_lp${threads} PROPERTIES
      ENVIRONMENT "LP_NUM_THREADS=${threads};POSTFX_DETERMINISM_DIR=${_digests};MESA_SHADER_CACHE_DISABLE=true"
      FIXTURES_SETUP determinism_digests LABELS "vulkan;glspirv;glglsl")
  endforeach()
  add_test(NAME determinism.same_across_thread_counts
    COMMAND postfx_determinism_tests --gtest_filter=Determinism.SameAcrossThreadCounts)
  set_tests_properties(determinism.same_across_thread_counts PROPERTIES
    ENVIRONMENT "POSTFX_DETERMINISM_DIR=${_digests}" FIXTURES_REQUIRED determinism_digests
    LABELS "vulkan;glspirv;glglsl")
endif()

# --- The demo's hosts (DemoBackend), headless with validation -------------------
if(TARGET postfx_demo_render)
  add_executable(postfx_demo_render_tests demo/vulkan_host_test.cpp)
  target_link_libraries(postfx_demo_render_tests PRIVATE postfx_demo_render GTest::gtest_main)
  postfx_warnings(postfx_demo_render_tests)
  gtest_discover_tests(postfx_demo_render_tests TEST_PREFIX "demo." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "gpu" ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # The GL host (demo/render/gl): headless OSMesa, KHR_debug on.
  add_executable(postfx_demo_gl_tests demo/gl_host_test.cpp)
  target_link_libraries(postfx_demo_gl_tests PRIVATE postfx_demo_render postfx_test_support GTest::gtest_main)
  postfx_warnings(postfx_demo_gl_tests)
  gtest_discover_tests(postfx_demo_gl_tests TEST_PREFIX "demo.gl." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "gpu" ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # The windowed present path needs an X display: run it on a private Xvfb
  # (the discovered entry above skips without a display).
  find_program(POSTFX_XVFB_RUN xvfb-run)
  if(POSTFX_XVFB_RUN)
    add_test(NAME demo.gl.windowed_xvfb
      COMMAND ${POSTFX_XVFB_RUN} -a -s "-screen 0 320x240x24" $<TARGET_FILE:postfx_demo_gl_tests>
              --gtest_filter=GlHostWindowed.*)
    set_tests_properties(demo.gl.windowed_xvfb PROPERTIES LABELS "gpu" ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  endif()
endif()

# --- The command-line tool, run as a process --------------------------------
if(POSTFX_BUILD_TOOLS AND POSTFX_BUILD_GL AND POSTFX_BUILD_VULKAN)
  add_executable(postfx_cli_tests cli/cli_test.cpp)
  target_link_libraries(postfx_cli_tests PRIVATE postfx_test_support GTest::gtest_main)
  target_compile_definitions(postfx_cli_tests PRIVATE
    POSTFX_CLI="$<TARGET_FILE:postfx>"
    POSTFX_CLI_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli_work"
    POSTFX_TEST_EFFECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/effects"
    POSTFX_BAD_INPUTS_DIR="${POSTFX_BAD_INPUTS_DIR}")
  add_dependencies(postfx_cli_tests postfx)
  postfx_warnings(postfx_cli_tests)
  gtest_discover_tests(postfx_cli_tests TEST_PREFIX "cli." TEST_FILTER "-CliTest.BadInputsAreRefusedWithOneLine"
                       PROPERTIES LABELS "cli")
  postfx_bad_input_rows(cli postfx_cli_tests "CliTest.BadInputsAreRefusedWithOneLine" cli)
endif()

# --- Steady state: a counting operator new, so its own binary ----------------
if(POSTFX_BUILD_GL AND POSTFX_BUILD_VULKAN)
  add_executable(postfx_steady_state_tests steady/steady_state_test.cpp)
  target_link_libraries(postfx_steady_state_tests PRIVATE postfx::core postfx::gl postfx::gl_osmesa postfx::vulkan
                        postfx::support GTest::gtest_main)
  target_compile_definitions(postfx_steady_state_tests PRIVATE
    POSTFX_TEST_EFFECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/effects")
  postfx_warnings(postfx_steady_state_tests)
  gtest_discover_tests(postfx_steady_state_tests TEST_PREFIX "steady." PROPERTIES LABELS "steady")
endif()

# --- The demo: scene renderer hosts, headless and windowed runs ----------------
if(TARGET postfx_demo_app)
  add_executable(postfx_demo_tests demo/demo_scene_test.cpp)
  target_link_libraries(postfx_demo_tests PRIVATE postfx_demo_app GTest::gtest_main)
  target_compile_definitions(postfx_demo_tests PRIVATE
    POSTFX_SAMPLE_GLTF_DIR="${POSTFX_SAMPLE_GLTF_DIR}")
  if(TARGET postfx_demo_scene_files)
    add_dependencies(postfx_demo_tests postfx_demo_scene_files)
  endif()
  postfx_warnings(postfx_demo_tests)
  gtest_discover_tests(postfx_demo_tests TEST_PREFIX "demo." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "demo" ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # The windowed mode under a private Xvfb, a few frames, validation on.
  foreach(backend vulkan gl)
    add_test(NAME demo.windowed_${backend}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demo/run_windowed.sh $<TARGET_FILE:postfx-demo> ${backend}
              --effect motion_blur_velocity --effect depth_of_field)
    set_tests_properties(demo.windowed_${backend} PROPERTIES LABELS "demo" TIMEOUT 120
      ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  endforeach()
endif()

# --- Side by side with vkBasalt (tools/vs_vkbasalt.sh; docs/vs-vkbasalt.md) ----
# The image side of the comparison: Xvfb screen dumps, the matched parameters,
# the CPU references and the models of vkBasalt's variants, PSNR, strips.
add_executable(postfx_vs_vkbasalt vkbasalt/vs_vkbasalt_main.cpp vkbasalt/xwd_image.cpp vkbasalt/vkbasalt_models.cpp
               reference/reference_lens.cpp reference/reference_fxaa.cpp reference/reference_lut.cpp
               reference/reference_color.cpp reference/reference_smaa.cpp)
target_include_directories(postfx_vs_vkbasalt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(postfx_vs_vkbasalt PRIVATE postfx::core postfx::core_internal postfx::support)
postfx_warnings(postfx_vs_vkbasalt)
# The bounded form (20 timed frames a run, ~1 minute): fails where an effect
# expected to match (lut) differs beyond its bound, where vkBasalt differs from
# the model of its variant beyond the bounds in run_vs_vkbasalt.sh, or where a
# capture fails. Only with vkBasalt installed (tools/setup.sh installs it).
if(TARGET postfx-demo AND TARGET postfx AND EXISTS /usr/share/vulkan/implicit_layer.d/vkBasalt.json)
  add_test(NAME vkbasalt.side_by_side
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vkbasalt/run_vs_vkbasalt.sh $<TARGET_FILE:postfx-demo>
            $<TARGET_FILE:postfx_vs_vkbasalt> $<TARGET_FILE:postfx> ${CMAKE_CURRENT_BINARY_DIR}/vs_vkbasalt_check
            --frames 20 --check)
  set_tests_properties(vkbasalt.side_by_side PROPERTIES LABELS "vkbasalt" TIMEOUT 300)
endif()

# --- The demo's bundled scene (no GPU) -----------------------------------------
if(TARGET postfx_demo_scene)
  add_executable(postfx_demo_scene_gen_tests demo/scene_gen_test.cpp)
  target_link_libraries(postfx_demo_scene_gen_tests PRIVATE postfx_demo_scene_gen TinyGLTF::TinyGLTF glm::glm
                        GTest::gtest_main)
  target_compile_definitions(postfx_demo_scene_gen_tests PRIVATE
    POSTFX_DEMO_SCENE_DIR="${POSTFX_DEMO_SCENE_DIR}"
    POSTFX_DEMO_SCENE_GEN="$<TARGET_FILE:postfx-demo-scene-gen>"
    POSTFX_SCENE_GEN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/scene_gen_work")
  add_dependencies(postfx_demo_scene_gen_tests postfx_demo_scene_files postfx-demo-scene-gen)
  postfx_warnings(postfx_demo_scene_gen_tests)
  gtest_discover_tests(postfx_demo_scene_gen_tests TEST_PREFIX "demo." PROPERTIES LABELS "unit")
  # glTF loading and validation
  add_executable(postfx_demo_scene_tests
    demo/gltf_loader_test.cpp
    demo/gltf_loader_errors_test.cpp
    demo/gltf_samples_test.cpp
    demo/gltf_fuzz_regressions_test.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/entry_gltf.cpp)
  target_link_libraries(postfx_demo_scene_tests PRIVATE postfx_demo_scene GTest::gtest_main)
  target_compile_definitions(postfx_demo_scene_tests PRIVATE
    POSTFX_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/fuzz/regressions"
    POSTFX_SAMPLE_GLTF_DIR="${POSTFX_SAMPLE_GLTF_DIR}"
    POSTFX_BAD_INPUTS_DIR="${POSTFX_BAD_INPUTS_DIR}")
  target_include_directories(postfx_demo_scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  postfx_warnings(postfx_demo_scene_tests)
  gtest_discover_tests(postfx_demo_scene_tests TEST_PREFIX "demo." TEST_FILTER "-GltfLoaderErrors.*" PROPERTIES LABELS "unit")
  postfx_bad_input_rows(gltf postfx_demo_scene_tests "GltfLoaderErrors.*" unit)
endif()

# The joined bad-input table (above): every source must have run.
list(LENGTH POSTFX_BAD_INPUT_SOURCES postfx_bad_input_source_count)
if(postfx_bad_input_source_count EQUAL 4)
  add_test(NAME docs.bad_inputs_table
    COMMAND ${CMAKE_COMMAND} -DROWS_DIR=${POSTFX_BAD_INPUTS_DIR} "-DSOURCES=cli|image|effect|gltf"
            -DDOC=${PROJECT_SOURCE_DIR}/docs/testing.md -P ${CMAKE_CURRENT_SOURCE_DIR}/support/bad_inputs_table.cmake)
  set_tests_properties(docs.bad_inputs_table PROPERTIES LABELS "unit" FIXTURES_REQUIRED bad_input_rows)
endif()
