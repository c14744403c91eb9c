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

# --- sanitizer and fuzzing builds (off by default; each in its own build folder) --------------
# DYNOPT_SANITIZE: everything with AddressSanitizer + UndefinedBehaviorSanitizer, any report
# fatal (scripts/test.sh --sanitize, build-asan/, GCC). DYNOPT_FUZZ: the same instrumentation
# plus libFuzzer's coverage, and the fuzz_<target> harnesses (tests/fuzz/, scripts/fuzz.sh,
# build-fuzz/, clang only); tests and benchmarks are then not needed.
option(DYNOPT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(DYNOPT_FUZZ "Build the libFuzzer harnesses fuzz_<target> (clang)" OFF)
if(DYNOPT_SANITIZE OR DYNOPT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DYNOPT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DYNOPT_FUZZ needs clang (libFuzzer): CXX=clang++-14 cmake ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# --- libraries --------------------------------------------------------------------------------
# Every sub-folder of engine/, bodies/, tasks/ and speech/ that holds .cpp files is a static
# library dynopt_<module>_<sub>, and app/ (without main.cpp) is dynopt_app. Each library links
# what it uses, listed below: the project's libraries it includes (PUBLIC, so they follow it),
# then the packages its own sources use. Dependencies go one way, engine <- bodies <- tasks <-
# speech <- app (inside the engine: core <- function <- ocp, integration, solver <- io <-
# transcription <- config <- components, study; io <- sweep), so no link group is needed.
set(DYNOPT_DEPS_engine_core Eigen3::Eigen)
set(DYNOPT_DEPS_engine_function dynopt_engine_core)
set(DYNOPT_DEPS_engine_ocp dynopt_engine_function)
set(DYNOPT_DEPS_engine_integration dynopt_engine_function PRIVATE SUNDIALS::cvodes)
set(DYNOPT_DEPS_engine_solver dynopt_engine_function PRIVATE PkgConfig::IPOPT)
set(DYNOPT_DEPS_engine_io dynopt_engine_function dynopt_engine_solver)
set(DYNOPT_DEPS_engine_transcription dynopt_engine_ocp dynopt_engine_integration dynopt_engine_io)
set(DYNOPT_DEPS_engine_config dynopt_engine_ocp dynopt_engine_solver dynopt_engine_transcription
  PRIVATE yaml-cpp)
set(DYNOPT_DEPS_engine_components dynopt_engine_config PRIVATE PkgConfig::IPOPT)
set(DYNOPT_DEPS_engine_study dynopt_engine_config dynopt_engine_io)
set(DYNOPT_DEPS_engine_sweep dynopt_engine_io dynopt_engine_config)
set(DYNOPT_DEPS_bodies_skeleton dynopt_engine_core)
set(DYNOPT_DEPS_bodies_muscle dynopt_engine_core)
set(DYNOPT_DEPS_bodies_paths dynopt_bodies_skeleton)
set(DYNOPT_DEPS_bodies_contact dynopt_bodies_muscle)
set(DYNOPT_DEPS_bodies_metabolics dynopt_bodies_muscle)
set(DYNOPT_DEPS_bodies_models dynopt_bodies_contact dynopt_bodies_metabolics dynopt_bodies_paths
  dynopt_engine_config dynopt_engine_ocp PRIVATE PkgConfig::TINYXML2)
set(DYNOPT_DEPS_tasks_examples dynopt_engine_config)
set(DYNOPT_DEPS_tasks_musculoskeletal dynopt_bodies_models dynopt_engine_config
  dynopt_engine_integration dynopt_engine_io dynopt_engine_solver)
set(DYNOPT_DEPS_tasks_results dynopt_tasks_musculoskeletal)
set(DYNOPT_DEPS_tasks_report dynopt_tasks_results dynopt_engine_study)
set(DYNOPT_DEPS_tasks_jump dynopt_tasks_results dynopt_engine_study)
set(DYNOPT_DEPS_tasks_walk dynopt_tasks_results dynopt_engine_study dynopt_engine_components)
set(DYNOPT_DEPS_speech_jaw dynopt_tasks_results)

foreach(module engine bodies tasks speech)
  file(GLOB _subs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/${module}/*)
  foreach(_dir ${_subs})
    if(IS_DIRECTORY ${_dir})
      get_filename_component(_sub ${_dir} NAME)
      file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${_dir}/*.cpp)
      if(_src)
        set(_lib dynopt_${module}_${_sub})
        if(NOT DEFINED DYNOPT_DEPS_${module}_${_sub})
          message(FATAL_ERROR "${module}/${_sub}/ has sources but no link list: add "
            "DYNOPT_DEPS_${module}_${_sub} (the libraries and packages it uses) to CMakeLists.txt")
        endif()
        add_library(${_lib} STATIC ${_src})
        target_include_directories(${_lib} PUBLIC ${PROJECT_SOURCE_DIR})
        target_link_libraries(${_lib} PUBLIC ${DYNOPT_DEPS_${module}_${_sub}})
        list(APPEND DYNOPT_${module}_LIBS ${_lib})
      endif()
    endif()
  endforeach()
endforeach()
if(DYNOPT_WITH_BULLET)
  target_link_libraries(dynopt_bodies_skeleton PRIVATE PkgConfig::BULLET)
  target_compile_definitions(dynopt_bodies_skeleton PUBLIC DYNOPT_WITH_BULLET=1)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(dynopt_engine_sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(dynopt_engine_sweep PRIVATE DYNOPT_WITH_MPI=1)
endif()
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

# --- command-line tool ------------------------------------------------------------------------
# app/: one file per subcommand and the registration of every module (dynopt_app), and main.cpp.
file(GLOB _app_src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM _app_src ${PROJECT_SOURCE_DIR}/app/main.cpp)
add_library(dynopt_app STATIC ${_app_src})
target_include_directories(dynopt_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynopt_app PUBLIC dynopt_engine_components dynopt_engine_study
  dynopt_engine_sweep dynopt_tasks_examples dynopt_tasks_report dynopt_tasks_jump
  dynopt_tasks_walk dynopt_speech_jaw)
add_executable(dynopt ${PROJECT_SOURCE_DIR}/app/main.cpp)
target_link_libraries(dynopt PRIVATE dynopt_app)

# --- test support -------------------------------------------------------------------------------
# tests/support/: code shared by tests and benchmarks only (synthetic skeletons); headers there
# that need no library (the known-answer problems) are used directly.
file(GLOB _support_src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/support/*.cpp)
if(_support_src AND (DYNOPT_BUILD_TESTS OR DYNOPT_BUILD_BENCHMARKS))
  add_library(dynopt_test_support STATIC ${_support_src})
  target_include_directories(dynopt_test_support PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(dynopt_test_support PUBLIC dynopt_bodies_skeleton)
endif()

if(DYNOPT_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED CONFIG)
  include(GoogleTest)
  # Tests mirror the sources: tests/<module>/<sub>/*_test.cpp is the executable
  # <module>_<sub>_tests, linked with the libraries of <module> (and, through their link lists,
  # of the modules below). Engine tests also use the known-answer example plants
  # (tasks/examples); tests/app/ links the application library and runs the built `dynopt`.
  set(DYNOPT_TEST_LIBS_engine ${DYNOPT_engine_LIBS} dynopt_tasks_examples)
  set(DYNOPT_TEST_LIBS_bodies ${DYNOPT_bodies_LIBS} dynopt_test_support)
  set(DYNOPT_TEST_LIBS_tasks ${DYNOPT_tasks_LIBS} ${DYNOPT_engine_LIBS})
  set(DYNOPT_TEST_LIBS_speech ${DYNOPT_speech_LIBS} ${DYNOPT_engine_LIBS})
  set(DYNOPT_TEST_LIBS_app dynopt_app)
  # one executable from the *_test.cpp files of a folder; tests of tasks, speech and app run
  # the built command-line tool too (DYNOPT_BINARY)
  # tests_<module>: every test executable of a module (cmake --build build --target tests_engine)
  foreach(module engine bodies tasks speech app)
    add_custom_target(tests_${module})
  endforeach()
  function(dynopt_add_tests _exe _dir _module)
    file(GLOB _tests CONFIGURE_DEPENDS ${_dir}/*_test.cpp)
    if(NOT _tests)
      return()
    endif()
    add_executable(${_exe} ${_tests})
    add_dependencies(tests_${_module} ${_exe})
    target_link_libraries(${_exe} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
    if(NOT _module STREQUAL "engine" AND NOT _module STREQUAL "bodies")
      add_dependencies(${_exe} dynopt)
    endif()
    target_compile_definitions(${_exe} PRIVATE
      DYNOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      DYNOPT_BINARY="$<TARGET_FILE:dynopt>")
    # labelled by module (ctest -L engine), e.g. for the sanitized subset CI runs
    gtest_discover_tests(${_exe} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${_module})
  endfunction()
  foreach(module engine bodies tasks speech)
    file(GLOB _tsubs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/tests/${module}/*)
    foreach(_dir ${_tsubs})
      if(IS_DIRECTORY ${_dir})
        get_filename_component(_sub ${_dir} NAME)
        dynopt_add_tests(${module}_${_sub}_tests ${_dir} ${module} ${DYNOPT_TEST_LIBS_${module}})
      endif()
    endforeach()
  endforeach()
  dynopt_add_tests(app_tests ${PROJECT_SOURCE_DIR}/tests/app app ${DYNOPT_TEST_LIBS_app})
  # the HTML reports in headless Chromium (tests/browser; skips, exit 77, without node,
  # Chromium or web/node_modules); screenshots in build/report_browser/
  add_test(NAME report_browser
    COMMAND ${PROJECT_SOURCE_DIR}/tests/browser/report_browser_test.sh $<TARGET_FILE:dynopt>
            ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/report_browser)
  set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

if(DYNOPT_FUZZ)
  # one libFuzzer executable per input format (app/fuzz_inputs.hpp)
  foreach(_t task model osim guess sweep)
    add_executable(fuzz_${_t} ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_target.cpp)
    target_compile_definitions(fuzz_${_t} PRIVATE DYNOPT_FUZZ_TARGET="${_t}")
    target_link_libraries(fuzz_${_t} PRIVATE dynopt_app)
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(DYNOPT_BUILD_BENCHMARKS)
  # each tests/bench/<name>.cpp is its own executable bench_<name> (plain main, prints medians)
  file(GLOB _bench CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/bench/*.cpp)
  add_custom_target(benchmarks)
  foreach(_b ${_bench})
    get_filename_component(_bn ${_b} NAME_WE)
    add_executable(bench_${_bn} ${_b})
    target_link_libraries(bench_${_bn} PRIVATE dynopt_app dynopt_test_support)
    add_dependencies(benchmarks bench_${_bn})
  endforeach()
endif()
