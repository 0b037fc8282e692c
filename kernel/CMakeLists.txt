# The kernel: plain C11, GSL, libm; never Lua.
add_library(tt_kernel STATIC
  status.c
  fileio.c
  mesh.c
  build_icosphere.c
  build_hydra.c
  geometry.c
  cells.c
  energy.c
  state.c
  sim.c
  moves.c
  team.c
  activity.c
  shape.c
  api.c
  head.c
)
# The public API is one header, include/tentacle/tentacle.h (#include
# "tentacle/tentacle.h"); every other kernel header is private to the
# kernel. The white-box tests (tests/) see them through tt_kernel_internal;
# nothing else may (tests/check_repo.sh includes).
target_include_directories(tt_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(tt_kernel_internal INTERFACE)
target_include_directories(tt_kernel_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tt_kernel_internal INTERFACE tt_kernel)
# Threads: the second half of a split sweep (team.c, POSIX threads).
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
target_link_libraries(tt_kernel PUBLIC GSL::gsl m Threads::Threads)
set_target_properties(tt_kernel PROPERTIES POSITION_INDEPENDENT_CODE ON)
# GCC's straight-line (SLP) vectorizer packs pairs of the rows' scalar
# products into 2-lane vectors and pays more in shuffles than it saves, so
# it is off (docs/performance.md, method: build); the results are the same
# bit for bit (lane-wise IEEE operations either way). Loop vectorization
# stays on.
include(CheckCCompilerFlag)
check_c_compiler_flag(-fno-tree-slp-vectorize TT_HAVE_NO_SLP)
if(TT_HAVE_NO_SLP)
  target_compile_options(tt_kernel PRIVATE -fno-tree-slp-vectorize)
endif()

# No contraction of a * b + c into one fused multiply-add behind the code's
# back (GCC does none in C11 mode; Clang would): the geometry computes a row
# either one at a time or in 4-wide lanes, with fused multiply-adds exactly
# where the code asks for them (TT_FMA), and the two must give the same bits.
check_c_compiler_flag(-ffp-contract=off TT_HAVE_FP_CONTRACT)
if(TT_HAVE_FP_CONTRACT)
  target_compile_options(tt_kernel PRIVATE -ffp-contract=off)
endif()

# Frames (.vtu/.pvd), checkpoints and PNG pictures. zlib compresses the
# binary frames and gives the checkpoints' CRC-32 (both work without it);
# cairo draws the pictures (tt_render_png fails cleanly without it).
target_sources(tt_kernel PRIVATE vtu_write.c vtu_read.c checkpoint.c render.c)
find_package(ZLIB)
if(ZLIB_FOUND)
  target_compile_definitions(tt_kernel PRIVATE TT_HAVE_ZLIB)
  target_link_libraries(tt_kernel PUBLIC ZLIB::ZLIB)
endif()
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
endif()
if(CAIRO_FOUND)
  target_compile_definitions(tt_kernel PRIVATE TT_HAVE_CAIRO)
  target_link_libraries(tt_kernel PUBLIC PkgConfig::CAIRO)
endif()

# Defect charges and tubes (analysis.c).
target_sources(tt_kernel PRIVATE analysis.c ringdist.c)
# Tentacle observables on top of them (observe.c).
target_sources(tt_kernel PRIVATE observe.c)
