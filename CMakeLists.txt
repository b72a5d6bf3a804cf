cmake_minimum_required(VERSION 3.25)
project(rlx VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O3 without -ffast-math: results must not depend on reassociation (determinism).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
option(RLX_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(RLX_BUILD_TESTS "Build the Catch2 test suite" ON)
option(RLX_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RLX_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(RLX_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(muparser REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Boost REQUIRED)  # header-only parts (Boost.Math's distributions)
find_package(Threads REQUIRED)
# MuJoCo (the crane plant, plants/crane/): Debian's libmujoco-dev; its package config needs
# libqhull-dev installed.
find_package(mujoco REQUIRED)
# PLplot (rlx plot, rlx report) ships no CMake package config on Debian, only pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

# GCC 12 raises false -Wmaybe-uninitialized warnings inside its own AVX-512 headers (GCC bug
# 105593) for every Eigen user; they drown real warnings.
add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # clang does not know the flag
  add_compile_options(-Wno-maybe-uninitialized)
endif()
if(RLX_NATIVE)
  add_compile_options(-march=native)
endif()

# Sanitizer and fuzzing builds (docs/reliability.md, scripts/test-sanitize.sh). Every report
# is fatal (-fno-sanitize-recover), so a report fails the test that caused it; line tables
# only (-g1, clang's -gline-tables-only) keep the symbolised reports readable without the
# cost of full debug information.
if(RLX_SANITIZE)
  set(RLX_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_compile_options(${RLX_SANITIZERS} -fno-omit-frame-pointer -g1)
  add_link_options(${RLX_SANITIZERS})
endif()
if(RLX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RLX_FUZZ needs clang (libFuzzer): CXX=clang++-14 cmake ...")
  endif()
  # Coverage instrumentation for everything; only the fuzz targets link libFuzzer's main
  # (-fsanitize=fuzzer), so rlx and rlx_tests built here stay ordinary programs.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# One library per folder would over-split a small project; one static library holds
# everything below cli/, and the folders keep the dependency direction visible
# (core <- plants, rewards, learners <- scenarios <- results <- cli).
file(GLOB_RECURSE RLX_LIB_SOURCES CONFIGURE_DEPENDS
  core/*.cpp plants/*.cpp rewards/*.cpp learners/*.cpp scenarios/*.cpp results/*.cpp)
add_library(rlx_lib STATIC ${RLX_LIB_SOURCES})
target_include_directories(rlx_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Eigen's default EIGEN_FAST_MATH=1 is kept: it is what vectorises float tanh (4x faster
# networks); it is deterministic for a given instruction set, which is what byte-identical
# results across --jobs and shards need. It is not -ffast-math (no reassociation).
target_compile_definitions(rlx_lib PUBLIC RLX_VERSION="${PROJECT_VERSION}")
target_link_libraries(rlx_lib PUBLIC
  Eigen3::Eigen yaml-cpp SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense
  SUNDIALS::sunmatrixdense spdlog::spdlog fmt::fmt muparser::muparser nlohmann_json::nlohmann_json ZLIB::ZLIB
  Boost::headers Threads::Threads PkgConfig::PLPLOT mujoco::mujoco)

file(GLOB RLX_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(rlx ${RLX_CLI_SOURCES})
target_link_libraries(rlx PRIVATE rlx_lib CLI11::CLI11)

if(RLX_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  file(GLOB RLX_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(rlx_tests ${RLX_TEST_SOURCES})
  target_link_libraries(rlx_tests PRIVATE rlx_lib Catch2::Catch2)
  target_compile_definitions(rlx_tests PRIVATE
    RLX_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" RLX_BINARY="$<TARGET_FILE:rlx>")
  add_dependencies(rlx_tests rlx)
  # One CTest test per Catch2 test case, so `ctest -j N` runs them in parallel. Default
  # suite: everything except [slow] (`ctest -LE slow`); `ctest -L slow` or `rlx_tests [slow]`
  # runs the rest. The list is written after each build of rlx_tests.
  set(RLX_CTEST_FILE "${CMAKE_CURRENT_BINARY_DIR}/rlx_tests_list.cmake")
  # A sanitized test and every rlx it starts (children inherit the environment) stop at the
  # first report with exit code 86, which no rlx command uses, so a report in a child fails
  # the test even where the test expects exit 1 or 2; each report is also written to
  # sanitizer-reports/ in the build folder (scripts/test-sanitize.sh fails on any file there,
  # which catches children whose output a test discards).
  set(RLX_TEST_ENV "")
  if(RLX_SANITIZE)
    set(report_dir "${CMAKE_CURRENT_BINARY_DIR}/sanitizer-reports")
    file(MAKE_DIRECTORY "${report_dir}")  # the runtimes do not create it
    set(common "halt_on_error=1:exitcode=86:log_path=${report_dir}/report")
    set(RLX_TEST_ENV
        "ASAN_OPTIONS=${common}:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
        "UBSAN_OPTIONS=${common}:print_stacktrace=1"
        "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tests/sanitizer/lsan.supp:print_suppressions=0")
  endif()
  string(REPLACE ";" "|" RLX_TEST_ENV_ARG "${RLX_TEST_ENV}")  # one argument through COMMAND
  add_custom_command(TARGET rlx_tests POST_BUILD
    BYPRODUCTS "${RLX_CTEST_FILE}"
    COMMAND "${CMAKE_COMMAND}" -D "TEST_EXECUTABLE=$<TARGET_FILE:rlx_tests>"
            -D "CTEST_FILE=${RLX_CTEST_FILE}" -D "TEST_ENV=${RLX_TEST_ENV_ARG}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/scripts/discover_catch_tests.cmake"
    VERBATIM)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/rlx_tests_include.cmake"
    "if(EXISTS \"${RLX_CTEST_FILE}\")\n  include(\"${RLX_CTEST_FILE}\")\nelse()\n"
    "  add_test(rlx_tests_NOT_BUILT rlx_tests_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
    "${CMAKE_CURRENT_BINARY_DIR}/rlx_tests_include.cmake")
endif()

if(RLX_FUZZ)
  add_subdirectory(fuzz)
endif()

if(RLX_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB RLX_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
    foreach(src ${RLX_BENCH_SOURCES})
      get_filename_component(name ${src} NAME_WE)
      add_executable(${name} ${src})
      target_link_libraries(${name} PRIVATE rlx_lib benchmark::benchmark)
      target_compile_definitions(${name} PRIVATE RLX_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    endforeach()
  endif()
endif()
