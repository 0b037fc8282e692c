# Unit tests: one runner, one list (test_list.h); each entry is a ctest.
add_executable(tt_tests
  main.c
  test_mesh.c
  fixtures.c
  test_geometry.c
  test_moves.c
  test_split.c
  test_nematic.c
  test_build.c
  test_activity.c
  test_extremes.c
  test_shape.c

  test_physics.c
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

# Frames, checkpoints and pictures (test_io.c) write into the build tree;
# the VTK read-back of the frames runs when /usr/bin/python3 has vtk
# (Debian python3-vtk9), after io_vtk_frames has written them.
target_sources(tt_tests PRIVATE test_io.c)
target_compile_definitions(tt_tests PRIVATE TT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# Frames grown by the protocols, kept as checkpoints (tests/data/README.md).
target_compile_definitions(tt_tests PRIVATE TT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
execute_process(COMMAND /usr/bin/python3 -c "import vtk"
                RESULT_VARIABLE tt_python_vtk OUTPUT_QUIET ERROR_QUIET)
set_tests_properties(io_vtk_frames PROPERTIES FIXTURES_SETUP io_frames)
if(tt_python_vtk EQUAL 0)
  add_test(NAME vtk_readback
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_readback.py
                   ${CMAKE_CURRENT_BINARY_DIR}/io_frames)
  set_tests_properties(vtk_readback PROPERTIES LABELS unit FIXTURES_REQUIRED io_frames)
else()
  message(STATUS "python3 cannot import vtk: vtk_readback test not registered")
endif()

# Speed against accuracy (run by scripts/tradeoff, not by ctest).
add_executable(tt_tradeoff bench/tradeoff.c fixtures.c)
target_include_directories(tt_tradeoff PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tt_tradeoff PRIVATE tt_kernel)
add_executable(tt_pay bench/pay.c)
target_link_libraries(tt_pay PRIVATE tt_kernel)

# Defect charges, tubes and the tube builder (test_analysis.c).
target_sources(tt_tests PRIVATE test_analysis.c)

# Tentacle observables (test_observe.c).
target_sources(tt_tests PRIVATE test_observe.c)

# The repository itself (label repo): no tracked file refers to a path
# outside it, and README.md stays short (check_repo.sh).
add_test(NAME repo_paths
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_repo.sh ${PROJECT_SOURCE_DIR} paths)
add_test(NAME readme_length
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_repo.sh ${PROJECT_SOURCE_DIR} readme)
set_tests_properties(repo_paths readme_length PROPERTIES LABELS repo)
set_tests_properties(repo_paths PROPERTIES SKIP_RETURN_CODE 77)
