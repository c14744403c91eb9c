cmake_minimum_required(VERSION 3.20)
project(dynopt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

option(DYNOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DYNOPT_BUILD_BENCHMARKS "Build the benchmark target" ON)
option(DYNOPT_WITH_BULLET "Build the Bullet cross-check" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvodes)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
find_package(MPI COMPONENTS CXX)  # optional: `mpirun -n K dynopt sweep` (OpenMPI from Debian)
if(DYNOPT_WITH_BULLET)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64>=3.24)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

# Every sub-folder of engine/, bodies/, tasks/ and speech/ that holds .cpp files becomes a static
# library dynopt_<module>_<sub>; dynopt_all links them all as one group (static libraries may
# reference each other). Tests in tests/<module>/<sub>/ become the executable <module>_<sub>_tests.
set(DYNOPT_ALL_LIBS "")
foreach(module engine bodies tasks speech)
  file(GLOB _subs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/${module}/*)
  foreach(_dir ${_subs})
    if(IS_DIRECTORY ${_dir})
      get_filename_component(_sub ${_dir} NAME)
      file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${_dir}/*.cpp)
      if(_src)
        set(_lib dynopt_${module}_${_sub})
        add_library(${_lib} STATIC ${_src})
        target_include_directories(${_lib} PUBLIC ${PROJECT_SOURCE_DIR})
        target_link_libraries(${_lib} PUBLIC Eigen3::Eigen yaml-cpp SUNDIALS::cvodes PkgConfig::IPOPT
          PkgConfig::TINYXML2)
        if(DYNOPT_WITH_BULLET)
          target_link_libraries(${_lib} PUBLIC PkgConfig::BULLET)
          target_compile_definitions(${_lib} PUBLIC DYNOPT_WITH_BULLET=1)
        endif()
        if(_lib STREQUAL "dynopt_engine_sweep" AND MPI_CXX_FOUND)
          target_link_libraries(${_lib} PUBLIC MPI::MPI_CXX)
          target_compile_definitions(${_lib} PRIVATE DYNOPT_WITH_MPI=1)
        endif()
        list(APPEND DYNOPT_ALL_LIBS ${_lib})
        list(APPEND DYNOPT_${module}_LIBS ${_lib})
      endif()
    endif()
  endforeach()
endforeach()
# The numeric kernels of the plant's dynamics are compiled with -O3 in Release builds: at -O2
# GCC leaves Eigen's small fixed-size expressions (3-vectors, cross products, AutoDiff
# derivative vectors) as out-of-line calls (bench_fullbody_plant: skeleton forward dynamics
# ~0.7x, dynamics Jacobian ~0.8x with -O3). Not CPU-specific (no -march).
set(DYNOPT_O3_SOURCES
  bodies/skeleton/skeleton_algorithms.cpp
  bodies/paths/path_surrogate.cpp
  bodies/muscle/muscle_kernels.cpp
  bodies/contact/contact_kernels.cpp
  bodies/models/musculoskeletal_plant.cpp
  bodies/models/musculoskeletal_dynamics.cpp
  bodies/models/musculoskeletal_implicit.cpp
  bodies/models/musculoskeletal_outputs.cpp)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  foreach(_f ${DYNOPT_O3_SOURCES})
    set_source_files_properties(${PROJECT_SOURCE_DIR}/${_f} PROPERTIES COMPILE_OPTIONS "-O3")
  endforeach()
endif()
if(NOT DYNOPT_ALL_LIBS)
  message(FATAL_ERROR "no sources found")
endif()
add_library(dynopt_all INTERFACE)
target_include_directories(dynopt_all INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dynopt_all INTERFACE "$<LINK_GROUP:RESCAN,${DYNOPT_ALL_LIBS}>"
  Eigen3::Eigen yaml-cpp SUNDIALS::cvodes PkgConfig::IPOPT)
if(DYNOPT_WITH_BULLET)
  target_link_libraries(dynopt_all INTERFACE PkgConfig::BULLET)
endif()

# --- command-line tool ------------------------------------------------------------------------
add_executable(dynopt ${PROJECT_SOURCE_DIR}/app/main.cpp
  ${PROJECT_SOURCE_DIR}/app/report_command.cpp ${PROJECT_SOURCE_DIR}/app/model_command.cpp)
target_link_libraries(dynopt PRIVATE dynopt_all)

if(DYNOPT_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED CONFIG)
  include(GoogleTest)
  foreach(module engine bodies tasks speech)
    file(GLOB _tsubs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/tests/${module}/*)
    foreach(_dir ${_tsubs})
      if(IS_DIRECTORY ${_dir})
        get_filename_component(_sub ${_dir} NAME)
        file(GLOB_RECURSE _tests CONFIGURE_DEPENDS ${_dir}/*_test.cpp)
        if(_tests)
          set(_exe ${module}_${_sub}_tests)
          add_executable(${_exe} ${_tests})
          # engine tests link only the engine; bodies tests the engine and bodies; others all.
          if(module STREQUAL "engine" AND NOT _sub STREQUAL "cli")
            set(_libs ${DYNOPT_engine_LIBS} dynopt_tasks_examples)
          elseif(module STREQUAL "bodies")
            set(_libs ${DYNOPT_engine_LIBS} ${DYNOPT_bodies_LIBS})
          else()
            set(_libs ${DYNOPT_ALL_LIBS})
            add_dependencies(${_exe} dynopt)
          endif()
          target_link_libraries(${_exe} PRIVATE "$<LINK_GROUP:RESCAN,${_libs}>"
            Eigen3::Eigen yaml-cpp SUNDIALS::cvodes PkgConfig::IPOPT GTest::gtest_main GTest::gmock)
          if(DYNOPT_WITH_BULLET)
            target_link_libraries(${_exe} PRIVATE PkgConfig::BULLET)
          endif()
          target_compile_definitions(${_exe} PRIVATE
            DYNOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
            DYNOPT_BINARY="$<TARGET_FILE:dynopt>")
          gtest_discover_tests(${_exe} DISCOVERY_TIMEOUT 120)
        endif()
      endif()
    endforeach()
  endforeach()
  # the HTML reports in headless Chromium (tests/browser; skips, exit 77, without node,
  # Chromium or web/node_modules); screenshots in build/report_browser/
  add_test(NAME report_browser
    COMMAND ${PROJECT_SOURCE_DIR}/tests/browser/report_browser_test.sh $<TARGET_FILE:dynopt>
            ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/report_browser)
  set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

if(DYNOPT_BUILD_BENCHMARKS)
  # each tests/bench/<name>.cpp is its own executable bench_<name> (plain main, prints medians)
  file(GLOB _bench CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/bench/*.cpp)
  add_custom_target(benchmarks)
  foreach(_b ${_bench})
    get_filename_component(_bn ${_b} NAME_WE)
    add_executable(bench_${_bn} ${_b})
    target_link_libraries(bench_${_bn} PRIVATE dynopt_all)
    add_dependencies(benchmarks bench_${_bn})
  endforeach()
endif()
