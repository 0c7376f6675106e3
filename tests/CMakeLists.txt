find_package(GTest REQUIRED)
include(GoogleTest)

# Test support: allocation counter (replaces global operator new/delete in the test binary).
add_library(terraforce_test_support STATIC support/alloc_counter.cpp)
target_include_directories(terraforce_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(terraforce_test_support PUBLIC terraforce_options GTest::gtest)

# One test executable per tests/<layer>/<unit>_test.cpp, linked against its layer.
foreach(layer core model control sim fit io)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  foreach(src IN LISTS tests)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${layer}_${name} ${src})
    target_link_libraries(${layer}_${name} PRIVATE terraforce_${layer} terraforce_test_support
                                                   GTest::gtest_main)
    target_compile_definitions(${layer}_${name} PRIVATE
      TERRAFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      TERRAFORCE_CLI="$<TARGET_FILE:terraforce>")
    gtest_discover_tests(${layer}_${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                         TEST_PREFIX "${layer}."
                         DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()
