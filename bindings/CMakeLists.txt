# The Lua layer: the C module `tentacle` (module/: tentacle.so, for stock
# lua5.4's require "tentacle"), the host program `tentacle` with the same
# API built in (host/), and the package's Lua library (lua/). Both targets
# are written here, to build/bindings/, where the scripts and docs expect
# them. Lua 5.4 from find_package(Lua) or, failing that, pkg-config.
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

# the ParaView script (docs/pictures.md), beside the protocols
configure_file(paraview/tentacle-paraview.py ${TT_STAGE}/share/tentacle/tentacle-paraview.py
               COPYONLY)

set(TT_BINDINGS_OUT ${CMAKE_CURRENT_BINARY_DIR})
add_subdirectory(module)
add_subdirectory(host)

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
