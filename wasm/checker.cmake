# The self-check page's checker: shadestep's text/ math/ problem/ derive/ check/ and the JSON
# of a value, compiled to WebAssembly and linked by Emscripten's em++ into one JavaScript
# file (CHECKER_JS, which CMakeLists.txt embeds in the page; included from there, so that
# the outputs are in the directory of the target that depends on them). Each source is an
# object of its own, compiled beside the rest of the build, and again only when it or a
# header it includes (its depfile) changes; the link alone runs em++'s optimiser.

# Moodle's bank and responses, and the LaTeX report: not for the page's marking.
set(wasm_sources "")
foreach(dir text math problem derive check)
  file(GLOB dir_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${dir}/*.cpp)
  list(APPEND wasm_sources ${dir_sources})
endforeach()
list(REMOVE_ITEM wasm_sources ${PROJECT_SOURCE_DIR}/src/check/moodle_bank.cpp
     ${PROJECT_SOURCE_DIR}/src/check/moodle_responses.cpp ${PROJECT_SOURCE_DIR}/src/check/render_check_latex.cpp)
list(APPEND wasm_sources ${PROJECT_SOURCE_DIR}/src/render/render_json.cpp ${PROJECT_SOURCE_DIR}/wasm/checker_main.cpp)

# Only the libraries' headers: -I/usr/include would put glibc's headers before emscripten's.
set(include_dir ${PROJECT_BINARY_DIR}/wasm/include)
file(MAKE_DIRECTORY ${include_dir})
foreach(lib fmt nlohmann fast_float)
  file(CREATE_LINK /usr/include/${lib} ${include_dir}/${lib} SYMBOLIC)
endforeach()

set(compile_flags -std=c++20 -O2 -fexceptions -DFMT_HEADER_ONLY "-DSHADESTEP_VERSION=\"page\"" -I${PROJECT_SOURCE_DIR}/src
    -I${include_dir})
# em++ compiles a source by running its clang with flags of its own, which `em++ --cflags`
# prints (followed by the flags it was given, of which only -fexceptions changes its own): the
# sources are compiled by that clang with those flags, which makes the same objects without
# starting em++'s Python for each (half a second a source).
execute_process(COMMAND ${SHADESTEP_EMXX} --cflags -fexceptions OUTPUT_VARIABLE em_cflags
                OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
separate_arguments(em_cflags UNIX_COMMAND "${em_cflags}")
execute_process(COMMAND em-config LLVM_ROOT OUTPUT_VARIABLE em_llvm OUTPUT_STRIP_TRAILING_WHITESPACE
                COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND em-config CLANG_ADD_VERSION OUTPUT_VARIABLE em_clang_version OUTPUT_STRIP_TRAILING_WHITESPACE
                COMMAND_ERROR_IS_FATAL ANY)
set(em_clang ${em_llvm}/clang++)
if(em_clang_version)
  set(em_clang ${em_clang}-${em_clang_version})
endif()
# Through the C++ build's launcher (ccache, CMakeLists.txt), when it has one.
set(em_launcher ${CMAKE_CXX_COMPILER_LAUNCHER})
set(objects "")
foreach(source ${wasm_sources})
  file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${source})
  set(object ${PROJECT_BINARY_DIR}/wasm/objects/${name}.o)
  get_filename_component(object_dir ${object} DIRECTORY)
  file(MAKE_DIRECTORY ${object_dir})
  add_custom_command(
    OUTPUT ${object}
    COMMAND ${em_launcher} ${em_clang} ${em_cflags} ${compile_flags} -MD -MF ${object}.d -c ${source} -o ${object}
    DEPENDS ${source}
    DEPFILE ${object}.d
    COMMENT "Compiling ${name} to WebAssembly"
    VERBATIM)
  list(APPEND objects ${object})
endforeach()

# Emscripten's JavaScript optimiser needs Debian's acorn (in /usr/share/nodejs).
add_custom_command(
  OUTPUT ${CHECKER_JS}
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs ${SHADESTEP_EMXX} -O2 -fexceptions ${objects}
          -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,node
          -sEXPORTED_FUNCTIONS=_shadestep_load,_shadestep_mark -sEXPORTED_RUNTIME_METHODS=ccall -sMODULARIZE=1
          -sEXPORT_NAME=ShadestepChecker -o ${CHECKER_JS}.tmp.js
  COMMAND ${CMAKE_COMMAND} -E rename ${CHECKER_JS}.tmp.js ${CHECKER_JS}
  DEPENDS ${objects}
  COMMENT "Linking the checker's WebAssembly (em++)"
  VERBATIM)
