# The Lua layer: the C module `tentacle` (tentacle.so, for stock lua5.4's
# require "tentacle") and the host program `tentacle` with the same API
# built in. Lua 5.4 from find_package(Lua) or, failing that, pkg-config.
find_package(Lua 5.4 QUIET)
if(LUA_FOUND AND LUA_VERSION_STRING VERSION_GREATER_EQUAL 5.4
   AND LUA_VERSION_STRING VERSION_LESS 5.5)
  set(TT_LUA_INCLUDE ${LUA_INCLUDE_DIR})
  set(TT_LUA_LIBS ${LUA_LIBRARIES})
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TT_LUA REQUIRED lua5.4)
  set(TT_LUA_INCLUDE ${TT_LUA_INCLUDE_DIRS})
  set(TT_LUA_LIBS ${TT_LUA_LINK_LIBRARIES})
endif()

set(tt_lua_sources ltentacle.c lopt.c lsim.c lsel.c lselect.c lhead.c lactivity.c lstage.c
                   lparams.c lio.c lanalysis.c lobserve.c lshape.c)

# the Lua parts of the module (lparams.lua, ljson.lua), compiled in as
# byte arrays (embed.cmake): require "tentacle" needs no file of them
foreach(part lparams ljson)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${part}_lua.c
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/${part}.lua
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${part}_lua.c -DNAME=tt_${part}_lua
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${part}.lua embed.cmake
    COMMENT "Embedding ${part}.lua")
  list(APPEND tt_lua_sources ${CMAKE_CURRENT_BINARY_DIR}/${part}_lua.c)
endforeach()

# The package's Lua modules (bindings/lua/tentacle/*.lua: require
# "tentacle.run", "tentacle.hydra", ...) and the protocols, staged in the
# build tree where they are installed relative to the program: the host
# looks in PREFIX/share (PREFIX the directory above its own), which for
# build/bindings/tentacle is build/share, as for an installed P/bin/tentacle.
get_filename_component(TT_STAGE ${CMAKE_CURRENT_BINARY_DIR} DIRECTORY)
set(TT_STAGE ${TT_STAGE} PARENT_SCOPE)
file(GLOB TT_LUA_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/tentacle/*.lua)
file(GLOB TT_LUA_WRITERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/tentacle/writers/*.lua)
file(GLOB TT_PROTOCOLS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/protocols/*.lua)
set(TT_LUA_MODULES ${TT_LUA_MODULES} PARENT_SCOPE)
set(TT_LUA_WRITERS ${TT_LUA_WRITERS} PARENT_SCOPE)
set(TT_PROTOCOLS ${TT_PROTOCOLS} PARENT_SCOPE)
foreach(f ${TT_LUA_MODULES})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${TT_STAGE}/share/lua/5.4/tentacle/${n} COPYONLY)
endforeach()
foreach(f ${TT_LUA_WRITERS})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${TT_STAGE}/share/lua/5.4/tentacle/writers/${n} COPYONLY)
endforeach()
foreach(f ${TT_PROTOCOLS})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${TT_STAGE}/share/tentacle/protocols/${n} COPYONLY)
endforeach()

# the binding code, compiled once (position independent) for both targets
add_library(tt_lua OBJECT ${tt_lua_sources})
target_include_directories(tt_lua PUBLIC ${TT_LUA_INCLUDE})
target_link_libraries(tt_lua PUBLIC tt_kernel)
target_compile_definitions(tt_lua PRIVATE TT_VERSION="${PROJECT_VERSION}")
set_target_properties(tt_lua PROPERTIES POSITION_INDEPENDENT_CODE ON
                      C_VISIBILITY_PRESET hidden)

# require "tentacle" from stock lua5.4 (LUA_CPATH=<build>/bindings/?.so);
# Lua's own symbols come from the interpreter, so liblua is not linked
add_library(tentacle_module MODULE $<TARGET_OBJECTS:tt_lua>)
target_link_libraries(tentacle_module PRIVATE tt_kernel)
set_target_properties(tentacle_module PROPERTIES OUTPUT_NAME tentacle PREFIX "")
target_link_options(tentacle_module PRIVATE -Wl,--exclude-libs,ALL)

# the host program; `tentacle sweep`'s Lua part (sweep.lua) is compiled in
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sweep_lua.c
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/sweep.lua
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_lua.c -DNAME=tt_sweep_lua
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS sweep.lua embed.cmake
  COMMENT "Embedding sweep.lua")
add_executable(tentacle tentacle.c sweep.c ${CMAKE_CURRENT_BINARY_DIR}/sweep_lua.c
               $<TARGET_OBJECTS:tt_lua>)
target_include_directories(tentacle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tentacle PRIVATE ${TT_LUA_INCLUDE})
target_link_libraries(tentacle PRIVATE tt_kernel ${TT_LUA_LIBS} m)
target_compile_definitions(tentacle PRIVATE TT_VERSION="${PROJECT_VERSION}")
set_target_properties(tentacle PROPERTIES ENABLE_EXPORTS ON)


# The Lua API fuzzer (tests/fuzz/api.lua), short fixed-seed runs through
# the host program; label "fuzz" (scripts/test runs it under ASan+UBSan
# too). Seed 2 once found the directory-as-checkpoint abort. Longer
# runs: scripts/fuzz-api.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz-tmp)
foreach(seed 1 2)
  add_test(NAME fuzz_api_${seed}
           COMMAND $<TARGET_FILE:tentacle> run ${PROJECT_SOURCE_DIR}/tests/fuzz/api.lua
                   seed=${seed} calls=1500 limit=10)
  set_tests_properties(fuzz_api_${seed} PROPERTIES LABELS fuzz TIMEOUT 300
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz-tmp
    ENVIRONMENT "TENTACLE_SRC=${PROJECT_SOURCE_DIR}")
endforeach()

# The kill and disk-full campaign, short (scripts/campaign-faults short:
# 4 kill trials, 4 disk-full trials on a tmpfs when root may mount one,
# skipped with a message otherwise). Longer: scripts/campaign-faults.
add_test(NAME faults_short
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/campaign-faults short $<TARGET_FILE:tentacle>)
set_tests_properties(faults_short PROPERTIES LABELS faults TIMEOUT 600)
