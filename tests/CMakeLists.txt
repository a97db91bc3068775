find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests mirror the library folders: tests/unit/<folder>/<file>_test.cpp.
file(GLOB_RECURSE UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE sph GTest::gtest GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE GEOSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Pipeline tests: every scene of data/ runs through the tools in a fresh folder.
file(GLOB SCENES CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/data/*)
foreach(scene_dir ${SCENES})
  if(IS_DIRECTORY ${scene_dir} AND EXISTS ${scene_dir}/scene.txt)
    get_filename_component(scene ${scene_dir} NAME)
    add_test(NAME pipeline.${scene}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/run_scene.sh
                     ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${scene})
    set_tests_properties(pipeline.${scene} PROPERTIES TIMEOUT 900)
  endif()
endforeach()
# Regression tests: every recipe of reference/ (a short run of one mode or option) is diffed
# against its stored outputs (docs/references.md).
file(GLOB REFERENCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/reference/*/recipe)
foreach(recipe ${REFERENCES})
  get_filename_component(dir ${recipe} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  add_test(NAME reference.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/reference.sh check
                   ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${name})
  set_tests_properties(reference.${name} PROPERTIES TIMEOUT 600)
endforeach()
file(GLOB PIPELINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/test_*.sh)
foreach(script ${PIPELINE_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME pipeline.${name}
           COMMAND ${script} ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(pipeline.${name} PROPERTIES TIMEOUT 1800)
endforeach()

# The allocation counter that tests/pipeline/test_allocations.sh preloads.
add_library(malloc_counter MODULE tools/malloc_counter.cpp)
target_link_libraries(malloc_counter PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(malloc_counter PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
