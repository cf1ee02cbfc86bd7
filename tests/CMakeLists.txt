find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per layer, tests/<layer>/*.cpp, linked to that layer only, so that a layer's
# tests build and run while other layers are being changed. The cli tests run the program itself.
foreach(layer engine measure output scene scenarios cli)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(sources)
    add_executable(test_${layer} ${sources})
    if(layer STREQUAL "cli")
      target_link_libraries(test_${layer} PRIVATE shearbox_scenarios GTest::gtest_main)
      add_dependencies(test_${layer} shearbox)
    elseif(layer STREQUAL "engine")  # the engine's tests build their beds with the scene generators
      target_link_libraries(test_${layer} PRIVATE shearbox_engine shearbox_scene GTest::gtest_main)
    else()
      target_link_libraries(test_${layer} PRIVATE shearbox_${layer} GTest::gtest_main)
    endif()
    target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${layer} PRIVATE
      SHEARBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SHEARBOX_BINARY="${CMAKE_BINARY_DIR}/shearbox")
    shearbox_warnings(test_${layer})
    # Label "sanitize": the tests fast enough to run under AddressSanitizer and
    # UndefinedBehaviorSanitizer (`make test-sanitize`, .ci/run); the slow ones, listed here as a
    # gtest filter, run in the plain build only. (A list in gtest_discover_tests' PROPERTIES loses
    # its second item, so the labels are set by sanitize_labels.cmake, included after discovery.)
    set(slow "")
    if(layer STREQUAL "engine")
      set(slow "Settling.*:Energy.*:RebuildPeak.*")
    elseif(layer STREQUAL "scenarios")
      set(slow "NormalLoad*:ReducedShearBoxConverged.*")
    elseif(layer STREQUAL "cli")
      set(slow "ShearBoxCheckpoint.*:Checkpoint.Real*")
    endif()
    if(slow)
      gtest_discover_tests(test_${layer} TEST_FILTER "-${slow}" TEST_LIST ${layer}_fast_tests DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 900 LABELS ${layer})
      gtest_discover_tests(test_${layer} TEST_FILTER "${slow}" DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 900 LABELS ${layer})
    else()
      gtest_discover_tests(test_${layer} TEST_LIST ${layer}_fast_tests DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 900 LABELS ${layer})
    endif()
    string(APPEND sanitize_labels "if(${layer}_fast_tests)\n"
           "  set_tests_properties(\${${layer}_fast_tests} PROPERTIES LABELS \"${layer};sanitize\")\nendif()\n")
  endif()
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sanitize_labels.cmake "${sanitize_labels}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/sanitize_labels.cmake)

# The scene parser under libFuzzer (fuzz/run-fuzz.sh builds it with clang++): 20000 inputs grown
# from fuzz/corpus/, passing when none crashes. On with SHEARBOX_FUZZ (the sanitize preset).
if(SHEARBOX_FUZZ)
  add_test(NAME fuzz_scene_parser COMMAND bash ${CMAKE_SOURCE_DIR}/fuzz/run-fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 20000)
  set_tests_properties(fuzz_scene_parser PROPERTIES TIMEOUT 900 LABELS fuzz)
endif()

# The series over MPI ranks gives the same results as on threads.
add_test(NAME mpi_sweep_equals_threaded COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.sh ${CMAKE_BINARY_DIR}/shearbox ${CMAKE_SOURCE_DIR})
set_tests_properties(mpi_sweep_equals_threaded PROPERTIES TIMEOUT 900 LABELS scenarios)

# The report (Python, through Debian's /usr/bin/python3 and its python3-* packages).
if(EXISTS ${CMAKE_SOURCE_DIR}/report/tests)
  add_test(NAME report_python
           COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_SOURCE_DIR}/report/tests -t ${CMAKE_SOURCE_DIR}/report -v)
  add_test(NAME report_reduced_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_reduced_run.sh ${CMAKE_BINARY_DIR}/shearbox ${CMAKE_SOURCE_DIR})
  set_tests_properties(report_reduced_run PROPERTIES TIMEOUT 900 LABELS report)
  set_tests_properties(report_python PROPERTIES TIMEOUT 900 LABELS report
                       ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/report;MPLBACKEND=Agg;SHEARBOX_BINARY=${CMAKE_BINARY_DIR}/shearbox")
endif()
