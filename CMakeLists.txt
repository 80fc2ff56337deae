cmake_minimum_required(VERSION 3.25)
project(werkbank VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "An assembly assistant for a workbench (Fritsch 2003)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WERKBANK_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(WERKBANK_UNITY_LIBRARIES "Compile each module library as a unity build (sanitizer CI)" OFF)
# Speech in and out (speech/): PocketSphinx and eSpeak NG from Debian. On by default; when
# the packages are missing the speech module builds without its engines and says so.
option(WERKBANK_SPEECH "Speech recognition and synthesis when PocketSphinx and eSpeak NG are installed" ON)
option(WERKBANK_BUILD_TESTS "Build the GoogleTest suites" ON)
# libFuzzer targets, one per parser (tests/fuzz/README.md, scripts/fuzz.sh): needs clang
# (Debian's clang-14 and libclang-rt-14-dev); everything is then compiled with
# -fsanitize=fuzzer-no-link,address,undefined and only the targets `fuzzers` are meant to be
# built.
option(WERKBANK_FUZZ "Build the libFuzzer targets (clang only; target fuzzers)" OFF)
# The benchmarks are configured but built only by their own target
# (`cmake --build build --target benchmarks`), so the test build stays fast.
option(WERKBANK_BUILD_BENCHMARKS "Configure the Google Benchmark programs (target benchmarks)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
if(WERKBANK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WERKBANK_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
include(WerkbankModules)

# Third-party packages, all from Debian (scripts/install-deps.sh).
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(SQLiteCpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio objdetect ml)
find_package(Threads REQUIRED)
# cpp-httplib (libcpp-httplib-dev) for the web view: Debian builds it as a library whose
# header needs the library's own definitions (OpenSSL, zlib, Brotli), which pkg-config gives.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
# libpq (libpq-dev): the assembly database on a PostgreSQL server (db/ only).
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET GLOBAL libpq)

set(WERKBANK_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# The modules, bottom-up. Allowed dependencies: cmake/WerkbankModules.cmake.
add_subdirectory(core)
add_subdirectory(assembly)
add_subdirectory(reasoning)
add_subdirectory(perception)
add_subdirectory(db)
add_subdirectory(dialog)
add_subdirectory(sim)
add_subdirectory(pipeline)
add_subdirectory(scenarios)
add_subdirectory(speech)
add_subdirectory(eval)
add_subdirectory(web)
add_subdirectory(cli)
add_subdirectory(app)

if(WERKBANK_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(WERKBANK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(WERKBANK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Fails the configure step when a module links something the module rules do not allow.
werkbank_check_dependencies()
