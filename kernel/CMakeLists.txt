# The kernel: plain C11, GSL, libm; never Lua.
add_library(tt_kernel STATIC
  status.c
  mesh.c
  build.c
  geometry.c
  cells.c
  energy.c
  sim.c
  moves.c
)
target_include_directories(tt_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tt_kernel PUBLIC GSL::gsl m)
set_target_properties(tt_kernel PROPERTIES POSITION_INDEPENDENT_CODE ON)
