# Unit tests: one runner, one list (test_list.h); each entry is a ctest.
add_executable(tt_tests
  main.c
  test_mesh.c
)
target_link_libraries(tt_tests PRIVATE tt_kernel)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/test_list.h tt_test_lines
     REGEX "^TT_TEST\\(")
foreach(line ${tt_test_lines})
  string(REGEX REPLACE "^TT_TEST\\(([a-z0-9_]+)\\).*" "\\1" name "${line}")
  add_test(NAME ${name} COMMAND tt_tests ${name})
endforeach()
