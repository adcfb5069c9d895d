cmake_minimum_required(VERSION 3.20)
project(shadestep VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Each target's sources compiled 8 at a time as one file (CMake's unity build): the
# headers' templates are then instantiated and compiled once a batch, not once a source
# (README, "Building"). A change recompiles its batch; -DSHADESTEP_UNITY_BUILD=OFF compiles
# each source alone. Names private to a source (anonymous namespaces) must be unique in
# their target, as in any unity build.
option(SHADESTEP_UNITY_BUILD "Compile the library's and the tests' sources in batches (unity build)" ON)
if(SHADESTEP_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
# ccache (Debian's, which scripts/setup installs) when it is there, in depend mode (the
# compiler's depfile, no preprocessing on a miss): a build folder built again takes its
# objects from the cache. base_dir makes paths in this tree relative, which lets the checker's
# WebAssembly objects hit from another clone too; a unity batch names its sources by their
# absolute paths, so the C++ objects hit only in the same folder (README, "Building").
find_program(SHADESTEP_CCACHE ccache)
option(SHADESTEP_USE_CCACHE "Compile through ccache when it is found" ON)
if(SHADESTEP_USE_CCACHE AND SHADESTEP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR} CCACHE_DEPEND=true
      ${SHADESTEP_CCACHE})
endif()

option(SHADESTEP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SHADESTEP_FUZZ "Build the libFuzzer targets fuzz/fuzz_problem and fuzz/fuzz_answers (clang)" OFF)
# One static executable: a process that maps no shared libraries and resolves no symbols at
# start-up costs half the CPU (README, "Measured"). The sanitizers need the dynamic runtime.
option(SHADESTEP_STATIC "Link the shadestep executable statically (not with the sanitizers)" ON)
if(SHADESTEP_SANITIZE OR SHADESTEP_FUZZ)
  set(SHADESTEP_STATIC OFF CACHE BOOL "Link the shadestep executable statically (not with the sanitizers)" FORCE)
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
if(SHADESTEP_STATIC)
  # Debian's libpng-dev and zlib1g-dev ship the static libraries beside the shared ones.
  # A build folder configured before without it keeps the shared libraries in its cache:
  # they are looked for again.
  foreach(var PNG_LIBRARY PNG_LIBRARY_RELEASE PNG_LIBRARY_DEBUG ZLIB_LIBRARY ZLIB_LIBRARY_RELEASE ZLIB_LIBRARY_DEBUG)
    if(DEFINED CACHE{${var}} AND NOT "${${var}}" MATCHES "\\.a$")
      unset(${var} CACHE)
    endif()
  endforeach()
  set(saved_suffixes ${CMAKE_FIND_LIBRARY_SUFFIXES})
  set(CMAKE_FIND_LIBRARY_SUFFIXES .a)
  find_package(PNG REQUIRED)
  set(CMAKE_FIND_LIBRARY_SUFFIXES ${saved_suffixes})
  # Debian ships no static fmt: its implementation is compiled once, from its headers.
  add_library(fmt_static STATIC cmake/fmt_library.cpp)
  target_include_directories(fmt_static SYSTEM PUBLIC $<TARGET_PROPERTY:fmt::fmt,INTERFACE_INCLUDE_DIRECTORIES>)
  set(FMT_TARGET fmt_static)
else()
  find_package(PNG REQUIRED)  # Debian: libpng-dev, for --pictures
  set(FMT_TARGET fmt::fmt)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(SHADESTEP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC 12 reports false maybe-uninitialized warnings inside libstdc++'s <regex> (used by
  # Catch2) when AddressSanitizer instruments it; the plain build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHADESTEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHADESTEP_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  # The library is instrumented for libFuzzer's coverage and checked by ASan and UBSan; the
  # targets link libFuzzer itself (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The document frames are compiled into the binary, so it runs from anywhere;
# --template FILE replaces one at run time.
file(GLOB_RECURSE TEMPLATE_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS templates/*.mustache)
set(EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED_CPP} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
          "-DFILES=${TEMPLATE_FILES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_templates.cmake
  DEPENDS ${TEMPLATE_FILES} cmake/embed_templates.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  VERBATIM)

# The self-check page (solve --format page) embeds shadestep's checker compiled to
# WebAssembly by Emscripten (wasm/checker.cmake: an object a source, built side by side with
# the rest), and KaTeX (Debian's libjs-katex). Without em++ the rest builds and --format page
# says how to get it. A second build of the same tree (the sanitizers') can embed the first
# one's checker instead of compiling it again: -DSHADESTEP_CHECKER_JS=build/wasm/checker.js.
find_program(SHADESTEP_EMXX em++)
option(SHADESTEP_PAGE "Compile the self-check page's checker to WebAssembly when em++ is found" ON)
set(SHADESTEP_CHECKER_JS "" CACHE FILEPATH "A checker.js built already, embedded instead of compiling one")
set(KATEX_DIR /usr/share/javascript/katex)
set(PAGE_DEPENDS templates/page/page.js cmake/embed_page.cmake)
set(CHECKER_JS "")
if(SHADESTEP_CHECKER_JS)
  get_filename_component(CHECKER_JS ${SHADESTEP_CHECKER_JS} ABSOLUTE)
  if(NOT EXISTS ${CHECKER_JS})
    message(FATAL_ERROR "SHADESTEP_CHECKER_JS: ${CHECKER_JS} does not exist (build the first tree with em++ first)")
  endif()
  list(APPEND PAGE_DEPENDS ${CHECKER_JS})
elseif(SHADESTEP_PAGE AND SHADESTEP_EMXX)
  set(CHECKER_JS ${CMAKE_CURRENT_BINARY_DIR}/wasm/checker.js)
  include(wasm/checker.cmake)
  list(APPEND PAGE_DEPENDS ${CHECKER_JS})
endif()
if(EXISTS ${KATEX_DIR}/katex.min.js)
  file(GLOB KATEX_FONTS ${KATEX_DIR}/fonts/*.woff2)
  list(APPEND PAGE_DEPENDS ${KATEX_DIR}/katex.min.js ${KATEX_DIR}/katex.min.css ${KATEX_FONTS})
endif()
set(EMBEDDED_PAGE_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_page.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_PAGE_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED_PAGE_CPP} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DKATEX=${KATEX_DIR}
          -DCHECKER=${CHECKER_JS} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_page.cmake
  DEPENDS ${PAGE_DEPENDS}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  VERBATIM)

# src/ in folders by layer (text, math, problem, derive, document, render, check, cli);
# cli/main.cpp is the executable, the rest is the library.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cpp)
# What compiling against the library needs (its headers, their libraries' headers): the unit
# tests compile against this alone, so that they need not wait for the library to be built.
add_library(shadestep_headers INTERFACE)
target_include_directories(shadestep_headers INTERFACE src)
target_compile_definitions(shadestep_headers INTERFACE SHADESTEP_VERSION="${PROJECT_VERSION}")
target_link_libraries(shadestep_headers INTERFACE ${FMT_TARGET} nlohmann_json::nlohmann_json CLI11::CLI11 PNG::PNG)
add_library(shadestep_core STATIC ${CORE_SOURCES} ${EMBEDDED_CPP})
target_link_libraries(shadestep_core PUBLIC shadestep_headers)
set_source_files_properties(${EMBEDDED_CPP} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(SHADESTEP_UNITY_BUILD)
  # To GCC a batch is one large unit, whose growth by inlining it then caps (large-unit-insns,
  # 10,000 by default), so that the library's batches ran 3 % more instructions than its
  # sources compiled alone; lifted, 5 % fewer (README, "Building").
  target_compile_options(shadestep_core PRIVATE $<$<CXX_COMPILER_ID:GNU>:--param=large-unit-insns=1000000>)
endif()
# The page's assets (render/page.h's page_asset) in a library of their own, which everything
# that links the core links after it: the core's sources then compile while the checker's
# WebAssembly is being built, instead of waiting for it.
add_library(shadestep_page_assets STATIC ${EMBEDDED_PAGE_CPP})
target_include_directories(shadestep_page_assets PRIVATE src)
# KaTeX's script holds bidirectional control characters in its strings, as it should.
target_compile_options(shadestep_page_assets PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-bidi-chars>)
target_link_libraries(shadestep_core INTERFACE shadestep_page_assets)

add_executable(shadestep src/cli/main.cpp)
target_link_libraries(shadestep PRIVATE shadestep_core)
if(SHADESTEP_STATIC)
  # -static-pie, not -static: a -static executable registers its unwind tables at start-up,
  # and the first exception thrown (--help, any bad input) sorts all of them, 20 million
  # instructions; a static PIE finds them through its header as a dynamic one does. Debian's
  # g++ and clang compile position-independent code by default, as this needs.
  target_link_options(shadestep PRIVATE -static-pie)
endif()

option(SHADESTEP_BENCH "Build the benchmarks in bench/ when Google Benchmark is found" ON)
if(SHADESTEP_BENCH)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING OR SHADESTEP_FUZZ)
  add_subdirectory(fuzz)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
