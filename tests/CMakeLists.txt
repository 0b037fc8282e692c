# Unit tests: one runner, one list (test_list.h); each entry is a ctest.
add_executable(tt_tests
  main.c
  test_mesh.c
  fixtures.c
  test_geometry.c
  test_moves.c
  test_nematic.c
  test_build.c
)
target_link_libraries(tt_tests PRIVATE tt_kernel)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/test_list.h tt_test_lines
     REGEX "^TT_TEST\\(")
foreach(line ${tt_test_lines})
  string(REGEX REPLACE "^TT_TEST\\(([a-z0-9_]+)\\).*" "\\1" name "${line}")
  add_test(NAME ${name} COMMAND tt_tests ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit)
endforeach()

# Benchmark program (prints figures; run by scripts/bench, not by ctest).
add_executable(tt_bench bench/bench.c)
target_link_libraries(tt_bench PRIVATE tt_kernel)
