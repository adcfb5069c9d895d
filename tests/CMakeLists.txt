find_package(Catch2 2 REQUIRED)
include(Catch)
find_program(PYTHON3 python3 REQUIRED)
find_program(NODE node REQUIRED)

# Unit tests: one Catch2 binary, one file per unit (vec_test.cpp tests vec.h).
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The sources compile as an object library against the library's headers alone, from the
# start of a build; the test binary links them once the library, the page's assets and the
# executable (which the tests run) are built.
add_library(shadestep_test_objects OBJECT main_test.cpp ${TEST_SOURCES})
target_link_libraries(shadestep_test_objects PRIVATE shadestep_headers Catch2::Catch2)
# main_test.cpp, Catch2's own implementation, alone: its CATCH_CONFIG_MAIN must come before
# Catch2's header.
set_source_files_properties(main_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(shadestep_test_objects PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)  # output_checks.h
# kainjow's Mustache, the engine render/templates.h replaced, is the oracle of templates_test.cpp.
find_path(MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)
target_include_directories(shadestep_test_objects PRIVATE ${MUSTACHE_INCLUDE_DIR})
target_compile_definitions(shadestep_test_objects PRIVATE
  SHADESTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SHADESTEP_BINARY="$<TARGET_FILE:shadestep>")
# The tests' own code, assertions and fixtures, at -O1, which compiles in 60 % of the time
# of -O2 (README, "Building"); the library they test is compiled as it ships.
target_compile_options(shadestep_test_objects PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1>)
add_executable(shadestep_tests $<TARGET_OBJECTS:shadestep_test_objects>)
target_link_libraries(shadestep_tests PRIVATE shadestep_core Catch2::Catch2)
add_dependencies(shadestep_tests shadestep)
catch_discover_tests(shadestep_tests)
# A test case's name with ";" becomes two ctest tests that run nothing (CMake splits lists there).
add_test(NAME test-names COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_names_check.py ${CMAKE_CURRENT_SOURCE_DIR})

# End-to-end, for every problem a course would set:
#   golden.*      the Markdown and JSON output, compared with reviewed files in tests/golden/;
#   reference.*   every step value against an independent Python implementation of the spec;
#   katex.*       every math span of the Markdown rendered by Debian's KaTeX.
file(GLOB PROBLEMS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/problems/*.json)
foreach(problem ${PROBLEMS})
  get_filename_component(name ${problem} NAME_WE)
  foreach(format md json)
    add_test(NAME golden.${name}.${format}
      COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:shadestep> -DPROBLEM=${problem}
              -DFORMAT=${format} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/${name}.${format}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.cmake)
  endforeach()
  foreach(variant "" "--carry;displayed" "--weights;linear" "--weights;notes;--decimals;3")
    string(REPLACE ";" "" suffix "${variant}")
    string(REPLACE "--" "." suffix "${suffix}")
    add_test(NAME reference.${name}${suffix}
      COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare.py $<TARGET_FILE:shadestep> ${problem} ${variant})
  endforeach()
  add_test(NAME katex.${name}
    COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/katex_check.js $<TARGET_FILE:shadestep> ${problem})
endforeach()
# The reference's own tests, on hand-worked values: the steps a light behind the surface and
# k_s = 0 leave out and the mistake specular-behind (reference_test.py); exact numbers,
# colour channel by channel and the other additions of the next format (test_reference.py).
add_test(NAME reference.self-test COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference/reference_test.py)
add_test(NAME reference.self-test.additions COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_reference.py)
# The incremental scan lines of the notes' example from y = 16 down to 2 (the edge BA gives
# way to AC at y = 5) against the reference, exact and carried as by hand.
foreach(variant "" "--carry;displayed" "--carry;displayed;--decimals;1" "--decimals;3")
  string(REPLACE ";" "" suffix "${variant}")
  string(REPLACE "--" "." suffix "${suffix}")
  add_test(NAME reference.example.rogers-scanlines${suffix}
    COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare.py $<TARGET_FILE:shadestep>
            ${CMAKE_CURRENT_SOURCE_DIR}/reference/examples/rogers-scanlines.json ${variant})
endforeach()
# 400 scan lines of a tall triangle whose vertices are off the pixel grid, every pixel against the reference.
foreach(variant "" "--carry;displayed")
  string(REPLACE ";" "" suffix "${variant}")
  string(REPLACE "--" "." suffix "${suffix}")
  add_test(NAME reference.scanlines.tall-400${suffix}
    COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare.py $<TARGET_FILE:shadestep>
            ${CMAKE_CURRENT_SOURCE_DIR}/scanlines/tall-400.json ${variant})
endforeach()
# Issue 9's reference (screen, barycentric and several points, the incremental scan lines).
add_test(NAME reference.self-test.scanlines COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_scanline_reference.py)

# LaTeX, PDF and figures (tests/latex_check.py; pdflatex, pdftotext and xmllint):
#   latex.NAME.{statement,solution,fragment}  typeset with no error, undefined reference or
#                                             overfull box wider than 5 pt;
#   latex.set                                 one problem set of every problem;
#   statement-numbers.NAME                    no result or vertex intensity in the statement;
#   svg.NAME                                  the figure parses as XML and the Markdown links it;
#   latex.specials, latex.unicode, pdf.failure  escaping, any character, and failed pdflatex runs.
set(LATEX_CHECK ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/latex_check.py)
foreach(problem ${PROBLEMS})
  get_filename_component(name ${problem} NAME_WE)
  foreach(mode statement solution fragment)
    add_test(NAME latex.${name}.${mode} COMMAND ${LATEX_CHECK} compile $<TARGET_FILE:shadestep> ${mode} ${problem})
  endforeach()
  add_test(NAME statement-numbers.${name} COMMAND ${LATEX_CHECK} statement-numbers $<TARGET_FILE:shadestep> ${problem})
  add_test(NAME svg.${name} COMMAND ${LATEX_CHECK} svg $<TARGET_FILE:shadestep> ${problem})
endforeach()
# A face given by 5 and 6 corners with 4-decimal coordinates (generated, seeded): the Given
# sentence that lists them overflowed the line by up to 49 pt before it could break ragged
# between two corners.
file(GLOB WIDE_CORNERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/latex/*-4-decimals.json)
foreach(mode statement solution fragment)
  add_test(NAME latex.wide-corners.${mode} COMMAND ${LATEX_CHECK} compile $<TARGET_FILE:shadestep> ${mode} ${WIDE_CORNERS})
endforeach()
# Every datum written as an expression: fractions, roots and angles in vectors, colours,
# corners and a plane. Given prints each typeset with its value, which must still break its
# lines, render in KaTeX and solve as the reference does.
set(EXPRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/latex/expressions-wide.json)
foreach(mode statement solution fragment)
  add_test(NAME latex.expressions.${mode} COMMAND ${LATEX_CHECK} compile $<TARGET_FILE:shadestep> ${mode} ${EXPRESSIONS})
endforeach()
add_test(NAME katex.expressions COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/katex_check.js $<TARGET_FILE:shadestep> ${EXPRESSIONS})
add_test(NAME reference.expressions
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare.py $<TARGET_FILE:shadestep> ${EXPRESSIONS})
# A statement with $…$ math in it (every kind the list allows), dollars that open nothing,
# \$ and the characters LaTeX and Markdown escape: typeset, rendered by KaTeX, in Moodle.
set(STATEMENT_MATH ${CMAKE_CURRENT_SOURCE_DIR}/latex/statement-math.json)
foreach(mode statement solution fragment)
  add_test(NAME latex.statement-math.${mode} COMMAND ${LATEX_CHECK} compile $<TARGET_FILE:shadestep> ${mode} ${STATEMENT_MATH})
endforeach()
add_test(NAME katex.statement-math COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/katex_check.js $<TARGET_FILE:shadestep> ${STATEMENT_MATH})
add_test(NAME moodle.statement-math COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/moodle_check.py bank $<TARGET_FILE:shadestep> ${STATEMENT_MATH})
add_test(NAME latex.set COMMAND ${LATEX_CHECK} compile $<TARGET_FILE:shadestep> both ${PROBLEMS})
add_test(NAME latex.set.statement COMMAND ${LATEX_CHECK} compile $<TARGET_FILE:shadestep> statement ${PROBLEMS})
# --part results, a key for markers: every problem's table of results, and nothing else.
add_test(NAME latex.set.results COMMAND ${LATEX_CHECK} compile $<TARGET_FILE:shadestep> results ${PROBLEMS})
add_test(NAME latex.specials
  COMMAND ${LATEX_CHECK} specials $<TARGET_FILE:shadestep> ${PROJECT_SOURCE_DIR}/problems/rogers-surface.json)
add_test(NAME latex.unicode
  COMMAND ${LATEX_CHECK} unicode $<TARGET_FILE:shadestep> ${PROJECT_SOURCE_DIR}/problems/rogers-surface.json)
add_test(NAME pdf.failure
  COMMAND ${LATEX_CHECK} pdf-failure $<TARGET_FILE:shadestep> ${PROJECT_SOURCE_DIR}/problems/rogers-surface.json)
add_test(NAME latex.template
  COMMAND ${LATEX_CHECK} template $<TARGET_FILE:shadestep> ${PROJECT_SOURCE_DIR}/examples/course-frame.tex.mustache
          ${PROJECT_SOURCE_DIR}/problems/rogers-surface.json)
# --pictures in LaTeX: included by a relative path, typeset, as a fragment and straight to a PDF.
add_test(NAME latex.pictures
  COMMAND ${LATEX_CHECK} pictures $<TARGET_FILE:shadestep> ${PROJECT_SOURCE_DIR}/problems/diamond-lamp-and-eye.json)
# The checker on the notes' own numbers for Rogers' example, verdict by verdict.
add_test(NAME check.notes-rogers
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_notes.py $<TARGET_FILE:shadestep>
          ${PROJECT_SOURCE_DIR}/problems/rogers-surface.json ${CMAKE_CURRENT_SOURCE_DIR}/answers/notes-rogers.json)
# The architecture: src/ in folders by layer, no include from a lower layer to a higher one.
# Moodle question banks (tests/moodle_check.py, xmllint): moodle.NAME reads each problem's bank
# back and compares every box with `shadestep check` and every mistake with the reference;
# moodle.variants the banks of ten variants of a template (each naming its variant);
# moodle.set one bank of all problems; moodle.hostile text that XML, HTML or Cloze would take.
foreach(problem ${PROBLEMS})
  get_filename_component(name ${problem} NAME_WE)
  add_test(NAME moodle.${name} COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/moodle_check.py bank $<TARGET_FILE:shadestep> ${problem})
endforeach()
add_test(NAME moodle.variants COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/moodle_check.py variants $<TARGET_FILE:shadestep>
         ${PROJECT_SOURCE_DIR}/examples/vary/rogers-surface.json 10)
add_test(NAME moodle.set COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/moodle_check.py set $<TARGET_FILE:shadestep> ${PROBLEMS})
add_test(NAME moodle.hostile COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/moodle_check.py hostile $<TARGET_FILE:shadestep>)
# A quiz's Responses report (issue 20, item 5), built to Moodle's shapes, re-marked as check
# marks the same answers as JSON, and the grade-import CSV read back by Moodle's import rules.
add_test(NAME moodle.responses COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/moodle_responses_check.py $<TARGET_FILE:shadestep>)

add_test(NAME layers COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/layers_check.py ${PROJECT_SOURCE_DIR}/src)
# The fuzz targets (fuzz/) with a plain main(): every seed they start from and every finding
# so far (tests/fuzz-regressions/) runs through them once, under their checks
# (fuzz/output_checks.h): no exception but InputError, one-line errors, valid UTF-8, no
# stand-alone nan or inf. A finding aborts the run.
add_test(NAME fuzz.problem
  COMMAND fuzz_problem_replay ${PROJECT_SOURCE_DIR}/problems ${CMAKE_CURRENT_SOURCE_DIR}/latex
          ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-regressions/problem)
add_test(NAME fuzz.answers
  COMMAND fuzz_answers_replay ${CMAKE_CURRENT_SOURCE_DIR}/answers ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-regressions/answers)

# Variants (issue 11): a template and a roster, each student's variant checked against the
# reference, their sheets and keys, and a class's submissions marked into one gradebook.
add_test(NAME vary.end-to-end COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/vary_check.py $<TARGET_FILE:shadestep>)
# A class's round trip (issue 20): a Moodle-style roster, named sheets with what to hand in,
# blanks, and a 30-row spreadsheet of answers marked as the same answers in JSON are.
add_test(NAME course.end-to-end COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/course_check.py $<TARGET_FILE:shadestep>)

# A lecturer's class (bench/make_class.py: right, rounded by hand, named mistakes, errors
# carried forward) generated and marked into one gradebook, for every problem: one point or
# several (rogers-centroid-and-a-point), lit or given intensities, a colour or a grey.
foreach(problem ${PROBLEMS})
  get_filename_component(name ${problem} NAME_WE)
  add_test(NAME make-class.${name}
    COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/make_class_check.py $<TARGET_FILE:shadestep> ${PROJECT_SOURCE_DIR}
            ${problem} 300)
endforeach()

# The executable is static (CMakeLists.txt, SHADESTEP_STATIC): it needs no shared library.
if(SHADESTEP_STATIC)
  add_test(NAME static-executable
    COMMAND sh -c "readelf -d \"$1\" | grep NEEDED && exit 1; readelf -h \"$1\" | grep -q 'DYN'" sh $<TARGET_FILE:shadestep>)
endif()

# The self-check page (solve --format page) in headless Chromium, network blocked: it marks
# as check --format json does. Skipped (77) only without Chromium or the WebAssembly checker.
add_test(NAME page.marks-as-check
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/page_check.py $<TARGET_FILE:shadestep> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/page-check)
set_tests_properties(page.marks-as-check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
