find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per layer: tests/<layer>/*.cpp.
foreach(layer engine measure output scene scenarios cli)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(sources)
    add_executable(test_${layer} ${sources})
    target_link_libraries(test_${layer} PRIVATE shearbox_scenarios GTest::gtest_main)
    target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${layer} PRIVATE
      SHEARBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SHEARBOX_BINARY="$<TARGET_FILE:shearbox>")
    add_dependencies(test_${layer} shearbox)
    shearbox_warnings(test_${layer})
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
