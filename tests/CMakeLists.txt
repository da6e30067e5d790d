find_package(doctest REQUIRED)

# One doctest binary per room; tests/<room>/test_<unit>.cpp.
function(hamilton_room_tests room)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${room} ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp ${sources})
  target_link_libraries(test_${room} PRIVATE ${ARGN} doctest::doctest fmt::fmt)
  hamilton_room(test_${room} tests)  # "tests/test_support.h"; the rooms under test come with their links
  target_compile_definitions(test_${room} PRIVATE
    HAMILTON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HAMILTON_BINARY="$<TARGET_FILE:hamilton>")
  add_dependencies(test_${room} hamilton)
  add_test(NAME ${room} COMMAND test_${room})
  set_tests_properties(${room} PROPERTIES TIMEOUT 1500)
endfunction()

hamilton_room_tests(common hamilton::common)
hamilton_room_tests(algebra hamilton::algebra)
hamilton_room_tests(generator hamilton::generator)
hamilton_room_tests(families hamilton::families hamilton::generator)  # the JSON printer renders the solutions checked there
hamilton_room_tests(grader hamilton::grader hamilton::generator)
hamilton_room_tests(cli hamilton::grader hamilton::generator)  # find_pdflatex for the generate tests
hamilton_room_tests(server hamilton::server Threads::Threads)

# hamilton serve in a real browser: Debian's chromium driven by playwright-core from npm
# (tests/browser, `npm ci` by scripts/setup.sh). Missing node, chromium or the modules
# is a failure, never a skip.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME browser COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/student_page.test.js)
else()
  add_test(NAME browser COMMAND sh -c "echo 'browser test: node is not installed (scripts/setup.sh installs it)' >&2; exit 1")
endif()
set_tests_properties(browser PROPERTIES TIMEOUT 300
  ENVIRONMENT "HAMILTON_BINARY=$<TARGET_FILE:hamilton>;HAMILTON_SCREENSHOT_DIR=${PROJECT_BINARY_DIR}")

# The verdict fuzzer (issue 22): 100,000 generated (exercise, answer) pairs through
# `hamilton compare`, judged by bench/verdict_fuzz.py's own mpmath judge, plus the stored
# regressions (tests/verdict/regressions.jsonl). Missing python3-mpmath is a failure.
add_test(NAME verdict_fuzz COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/verdict/run.sh)
set_tests_properties(verdict_fuzz PROPERTIES TIMEOUT 900
  ENVIRONMENT "HAMILTON_BINARY=$<TARGET_FILE:hamilton>")

# The house's rules read from the source (tests/house/check_rooms.py): includes and links
# only down the house, every throw a hamilton::Error. python3 is installed by scripts/setup.sh.
find_program(PYTHON3_EXECUTABLE python3 REQUIRED)
add_test(NAME house COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/house/check_rooms.py ${PROJECT_SOURCE_DIR})
set_tests_properties(house PROPERTIES TIMEOUT 60)
