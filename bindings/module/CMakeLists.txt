# The C module: the binding code (l*.c) and its Lua parts, compiled once
# as position-independent objects for both the module tentacle.so and
# the host program (../host).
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

add_library(tt_lua OBJECT ${tt_lua_sources})
target_include_directories(tt_lua PUBLIC ${TT_LUA_INCLUDE})
target_link_libraries(tt_lua PUBLIC tt_kernel)
set_target_properties(tt_lua PROPERTIES POSITION_INDEPENDENT_CODE ON
                      C_VISIBILITY_PRESET hidden)

# require "tentacle" from stock lua5.4 (LUA_CPATH=<build>/bindings/?.so);
# Lua's own symbols come from the interpreter, so liblua is not linked
add_library(tentacle_module MODULE $<TARGET_OBJECTS:tt_lua>)
target_link_libraries(tentacle_module PRIVATE tt_kernel)
set_target_properties(tentacle_module PROPERTIES OUTPUT_NAME tentacle PREFIX ""
                      LIBRARY_OUTPUT_DIRECTORY ${TT_BINDINGS_OUT})
target_link_options(tentacle_module PRIVATE -Wl,--exclude-libs,ALL)
