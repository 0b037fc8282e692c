# Unit tests: one runner, one list (test_list.h); each entry is a ctest.
add_executable(tt_tests
  main.c
  test_mesh.c
  fixtures.c
  build_tubes.c
  test_geometry.c
  test_moves.c
  test_split.c
  test_nematic.c
  test_build.c
  test_activity.c
  test_extremes.c
  test_shape.c

  test_physics.c
  test_bendmodes.c
  bendmodes.c
)
target_link_libraries(tt_tests PRIVATE tt_kernel_internal)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/test_list.h tt_test_lines
     REGEX "^TT_TEST\\(")
foreach(line ${tt_test_lines})
  string(REGEX REPLACE "^TT_TEST\\(([a-z0-9_]+)\\).*" "\\1" name "${line}")
  add_test(NAME ${name} COMMAND tt_tests ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit)
endforeach()

# Benchmark program (prints figures; run by scripts/bench, not by ctest).
add_executable(tt_bench bench/bench.c)
target_link_libraries(tt_bench PRIVATE tt_kernel_internal)

# Frames, checkpoints and pictures (test_io.c) write into the build tree;
# the VTK read-back of the frames runs when /usr/bin/python3 has vtk
# (Debian python3-paraview or python3-vtk9), after io_vtk_frames has written them.
target_sources(tt_tests PRIVATE test_io.c)
target_compile_definitions(tt_tests PRIVATE TT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                           TT_PROJECT_VERSION="${PROJECT_VERSION}")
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
add_executable(tt_tradeoff bench/tradeoff.c bench/tradeoff_sphere.c
               bench/tradeoff_cylinder.c bench/tradeoff_cost.c bench/tradeoff_tau.c
               bench/tradeoff_slow.c bench/tradeoff_out.c fixtures.c)
target_include_directories(tt_tradeoff PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tt_tradeoff PRIVATE tt_kernel_internal)
add_executable(tt_pay bench/pay.c)
target_link_libraries(tt_pay PRIVATE tt_kernel_internal)
# the bending stiffness per spherical harmonic (scripts/validate.lua)
add_executable(tt_bendmodes bench/bendmodes.c bendmodes.c)
target_include_directories(tt_bendmodes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tt_bendmodes PRIVATE tt_kernel_internal)

# Defect charges, tubes and the tube builder (test_analysis.c).
target_sources(tt_tests PRIVATE test_analysis.c)

# Tentacle observables (test_observe.c).
target_sources(tt_tests PRIVATE test_observe.c)

# The public header's setters and head patterns (test_api.c).
target_sources(tt_tests PRIVATE test_api.c)

# Lua specs (tests/lua/test_*.lua, busted under stock lua5.4 with
# LUA_CPATH at the built module; label "lua"), one ctest lua_test_NAME per
# file; the example specs (tests/examples/, through `tentacle test`); and
# luacheck over every Lua file of the repository (.luacheckrc)
find_program(TT_LUA_INTERPRETER NAMES lua5.4)
find_program(TT_BUSTED NAMES busted)
find_program(TT_LUACHECK NAMES luacheck)
set(tt_lua_tmp ${CMAKE_CURRENT_BINARY_DIR}/lua-tmp)
set(tt_lua_env
  "LUA_CPATH=$<TARGET_FILE_DIR:tentacle_module>/?.so\;\;"
  "LUA_PATH=${PROJECT_SOURCE_DIR}/bindings/lua/?.lua\;${CMAKE_CURRENT_SOURCE_DIR}/lua/?.lua\;${PROJECT_SOURCE_DIR}/protocols/?.lua\;\;"
  "TENTACLE_HOST=$<TARGET_FILE:tentacle>"
  "TENTACLE_SRC=${PROJECT_SOURCE_DIR}"
  "TENTACLE_TMP=${tt_lua_tmp}")
if(TT_LUA_INTERPRETER AND TT_BUSTED)
  file(GLOB tt_lua_tests ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_*.lua)
  foreach(t ${tt_lua_tests})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME lua_${name}
             COMMAND ${TT_LUA_INTERPRETER} ${TT_BUSTED} --output=plainTerminal ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(lua_${name} PROPERTIES LABELS lua ENVIRONMENT "${tt_lua_env}")
  endforeach()
  # tentacle sweep engine=slurm on a real local Slurm (scripts/slurm-local);
  # pending, reported skipped, outside CI when Slurm cannot start; failed in CI
  add_test(NAME slurm_sweep
           COMMAND ${TT_LUA_INTERPRETER} ${TT_BUSTED} --output=plainTerminal
                   ${CMAKE_CURRENT_SOURCE_DIR}/lua/slurm_sweep.lua
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(slurm_sweep PROPERTIES LABELS "lua;slurm" ENVIRONMENT "${tt_lua_env}"
                       SKIP_REGULAR_EXPRESSION "slurm_sweep: SKIPPED" TIMEOUT 300)
  # the examples of docs/testing.md, as a user runs them
  add_test(NAME spec_examples
           COMMAND $<TARGET_FILE:tentacle> test ${CMAKE_CURRENT_SOURCE_DIR}/examples
                   --output=plainTerminal
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(spec_examples PROPERTIES LABELS lua)
else()
  message(STATUS "no lua5.4 or no busted (Debian lua-busted): the Lua specs are not registered")
endif()
if(TT_LUACHECK)
  add_test(NAME luacheck
           COMMAND ${TT_LUACHECK} --no-color --config ${PROJECT_SOURCE_DIR}/.luacheckrc
                   protocols bindings scripts tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(luacheck PROPERTIES LABELS lua)
else()
  message(STATUS "no luacheck (Debian lua-check): the luacheck test is not registered")
endif()

# The repository itself (label repo): no tracked file refers to a path
# outside it, README.md stays short, every relative link of the Markdown
# files resolves, and the bindings see only the public
# kernel header, without include cycles (check_repo.sh).
add_test(NAME repo_paths
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_repo.sh ${PROJECT_SOURCE_DIR} paths)
add_test(NAME readme_length
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_repo.sh ${PROJECT_SOURCE_DIR} readme)
add_test(NAME repo_includes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_repo.sh ${PROJECT_SOURCE_DIR} includes)
add_test(NAME doc_links
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_repo.sh ${PROJECT_SOURCE_DIR} links)
# No include cycle among the modules of kernel/ and bindings/, and no
# call cycle among the kernel's, the module's and the host's objects
# (check_includes.sh).
add_test(NAME include_cycles
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_OBJECTS:tt_kernel> $<TARGET_OBJECTS:tt_lua> $<TARGET_OBJECTS:tentacle>
         COMMAND_EXPAND_LISTS)
set_tests_properties(repo_paths readme_length repo_includes doc_links include_cycles
                     PROPERTIES LABELS repo)
set_tests_properties(repo_paths doc_links PROPERTIES SKIP_RETURN_CODE 77)

# libFuzzer harnesses of the checkpoint and VTU readers (tests/fuzz/,
# built by scripts/fuzz-files with clang, outside this compiler's build)
# and a short run of each from a seed corpus of real outputs, when clang
# with libFuzzer is there (not in the sanitizer builds: the harnesses
# carry ASan+UBSan themselves). Longer runs: scripts/fuzz-files SECONDS.
find_program(TT_CLANG NAMES clang clang-14)
set(tt_fuzzer_ok OFF)
if(TT_CLANG AND NOT TT_SANITIZE AND NOT TT_TSAN)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz-probe.c
       "int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n);\n"
       "int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n) { (void)d; (void)n; return 0; }\n")
  execute_process(COMMAND ${TT_CLANG} -fsanitize=fuzzer,address,undefined
                          ${CMAKE_CURRENT_BINARY_DIR}/fuzz-probe.c
                          -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz-probe
                  RESULT_VARIABLE tt_fuzz_probe OUTPUT_QUIET ERROR_QUIET)
  if(tt_fuzz_probe EQUAL 0)
    set(tt_fuzzer_ok ON)
  endif()
endif()
if(tt_fuzzer_ok)
  set(tt_fuzz_dir ${CMAKE_CURRENT_BINARY_DIR}/file-fuzz)
  file(GLOB tt_kernel_sources ${PROJECT_SOURCE_DIR}/kernel/*.[ch]
       ${PROJECT_SOURCE_DIR}/kernel/include/tentacle/*.h)
  add_custom_command(
    OUTPUT ${tt_fuzz_dir}/fuzz_checkpoint ${tt_fuzz_dir}/fuzz_vtu
    COMMAND ${CMAKE_COMMAND} -E env CLANG=${TT_CLANG}
            ${PROJECT_SOURCE_DIR}/scripts/fuzz-files build ${tt_fuzz_dir}
    DEPENDS ${tt_kernel_sources} ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_checkpoint.c
            ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_vtu.c ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_io.h
            ${PROJECT_SOURCE_DIR}/scripts/fuzz-files
    COMMENT "libFuzzer harnesses of the checkpoint and VTU readers (clang)")
  add_custom_target(tt_file_fuzzers ALL DEPENDS ${tt_fuzz_dir}/fuzz_checkpoint ${tt_fuzz_dir}/fuzz_vtu)
  add_test(NAME fuzz_files
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz-files short 8 ${tt_fuzz_dir}
                   $<TARGET_FILE:tentacle>)
  set_tests_properties(fuzz_files PROPERTIES LABELS fuzz TIMEOUT 240)
else()
  message(STATUS "no clang with libFuzzer: the file fuzzing test is not registered")
endif()

# The C files keep the repository's format (.clang-format, clang-format 14):
# a file that clang-format would change fails, naming the file and line.
find_program(TT_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(TT_CLANG_FORMAT)
  add_test(NAME c_format
           COMMAND sh -c "find kernel bindings tests -name '*.[ch]' | sort | xargs '${TT_CLANG_FORMAT}' --dry-run -Werror --style=file"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(c_format PROPERTIES LABELS repo)
endif()

# The ParaView script on a small run, offscreen (pvpython under xvfb-run,
# which Debian's ParaView needs): skipped with a message when either is
# missing (Debian packages paraview, python3-paraview, xvfb).
find_program(TT_PVPYTHON NAMES pvpython)
find_program(TT_XVFB_RUN NAMES xvfb-run)
add_test(NAME paraview_script
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview_test.sh $<TARGET_FILE:tentacle>
                 ${TT_STAGE}/share/tentacle/tentacle-paraview.py ${CMAKE_CURRENT_BINARY_DIR}/paraview-tmp
                 "${TT_PVPYTHON}" "${TT_XVFB_RUN}")
set_tests_properties(paraview_script PROPERTIES LABELS lua SKIP_RETURN_CODE 77 TIMEOUT 600)
