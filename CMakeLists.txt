cmake_minimum_required(VERSION 3.22)
project(terraforce VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Wheel-soil contact model and force control for robotic terramechanics testbenches")

option(TERRAFORCE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TERRAFORCE_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(TERRAFORCE_BUILD_APPS "Build the terraforce command-line tool" ON)
option(TERRAFORCE_WERROR "Treat compiler warnings as errors" OFF)
option(TERRAFORCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Common compile settings for every terraforce target.
add_library(terraforce_options INTERFACE)
target_compile_features(terraforce_options INTERFACE cxx_std_20)
target_compile_options(terraforce_options INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<BOOL:${TERRAFORCE_WERROR}>:$<BUILD_INTERFACE:-Werror>>)
if(TERRAFORCE_SANITIZE)
  target_compile_options(terraforce_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(terraforce_options INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS terraforce_options EXPORT terraforceTargets)

# One library per layer; arrows point down only:
#   core <- model, control <- sim <- io <- apps ;  model <- fit
function(terraforce_layer name)
  cmake_parse_arguments(L "" "" "DEPS;PUBLIC_LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  set(scope PUBLIC)
  if(srcs)
    add_library(terraforce_${name} ${srcs})
    set_target_properties(terraforce_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()  # header-only so far
    add_library(terraforce_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(terraforce::${name} ALIAS terraforce_${name})
  set_target_properties(terraforce_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(terraforce_${name} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(terraforce_${name} ${scope} terraforce_options ${L_PUBLIC_LIBS})
  foreach(dep IN LISTS L_DEPS)
    target_link_libraries(terraforce_${name} ${scope} terraforce_${dep})
  endforeach()
  install(TARGETS terraforce_${name} EXPORT terraforceTargets)
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)

terraforce_layer(core)
terraforce_layer(model DEPS core)
terraforce_layer(control DEPS core)
terraforce_layer(sim DEPS model control PUBLIC_LIBS fmt::fmt)
terraforce_layer(fit DEPS model PUBLIC_LIBS Ceres::ceres)
terraforce_layer(io DEPS sim fit PUBLIC_LIBS yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)

if(TERRAFORCE_BUILD_APPS)
  find_package(CLI11 QUIET CONFIG)
  file(GLOB app_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/terraforce/*.cpp)
  add_executable(terraforce ${app_srcs})
  target_link_libraries(terraforce PRIVATE terraforce_io Threads::Threads)
  if(TARGET CLI11::CLI11)
    target_link_libraries(terraforce PRIVATE CLI11::CLI11)
  endif()
  set_target_properties(terraforce PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_compile_definitions(terraforce PRIVATE
    TERRAFORCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot.py"
    TERRAFORCE_VERSION="${PROJECT_VERSION}")
  install(TARGETS terraforce)
  install(FILES tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/terraforce)
endif()

if(TERRAFORCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TERRAFORCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT terraforceTargets NAMESPACE terraforce::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terraforce)
configure_package_config_file(cmake/terraforceConfig.cmake.in
  ${PROJECT_BINARY_DIR}/terraforceConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terraforce)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/terraforceConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/terraforceConfig.cmake
              ${PROJECT_BINARY_DIR}/terraforceConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terraforce)
