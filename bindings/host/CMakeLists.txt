# The host program `tentacle`: the module built in (its objects), the
# shared host functions, and `tentacle sweep` with its Lua part.
# sweep.lua is compiled in (../module/embed.cmake)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sweep_lua.c
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/sweep.lua
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_lua.c -DNAME=tt_sweep_lua
          -P ${PROJECT_SOURCE_DIR}/bindings/module/embed.cmake
  DEPENDS sweep.lua ${PROJECT_SOURCE_DIR}/bindings/module/embed.cmake
  COMMENT "Embedding sweep.lua")
add_executable(tentacle tentacle.c host.c sweep.c ${CMAKE_CURRENT_BINARY_DIR}/sweep_lua.c
               $<TARGET_OBJECTS:tt_lua>)
target_include_directories(tentacle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ../module)
target_include_directories(tentacle PRIVATE ${TT_LUA_INCLUDE})
target_link_libraries(tentacle PRIVATE tt_kernel ${TT_LUA_LIBS} m)
set_target_properties(tentacle PROPERTIES ENABLE_EXPORTS ON RUNTIME_OUTPUT_DIRECTORY ${TT_BINDINGS_OUT})
