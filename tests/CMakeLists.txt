find_package(doctest REQUIRED)

# One doctest binary per room; tests/<room>/test_<unit>.cpp.
function(hamilton_room_tests room)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${room} ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp ${sources})
  target_link_libraries(test_${room} PRIVATE ${ARGN} doctest::doctest fmt::fmt)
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
hamilton_room_tests(cli hamilton::grader)
