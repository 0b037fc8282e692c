cmake_minimum_required(VERSION 3.18)
# the version is the public header's (TT_VERSION_MAJOR, _MINOR, _PATCH)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/kernel/include/tentacle/tentacle.h tt_version_lines
     REGEX "^#define TT_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*TT_VERSION_${part} ([0-9]+).*" "\\1" tt_version_${part} "${tt_version_lines}")
endforeach()
project(tentacle VERSION ${tt_version_MAJOR}.${tt_version_MINOR}.${tt_version_PATCH} LANGUAGES C)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TT_WERROR "Treat warnings as errors" OFF)
option(TT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TT_NATIVE "Optimize for the building machine's processor (-march=native)" ON)
option(TT_TSAN "Build with ThreadSanitizer (the split sweeps' two threads)" OFF)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(TT_WERROR)
  add_compile_options(-Werror)
endif()
if(TT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TT_TSAN)
  if(TT_SANITIZE)
    message(FATAL_ERROR "TT_TSAN and TT_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# -O2 keeps floating point strict (no -ffast-math; ISO C11 mode leaves
# FMA contraction off): the same seed gives the same bits on the same build.
# -fno-math-errno only drops errno for sqrt and friends (nothing reads it),
# which lets the compiler vectorize the batched square roots of the moves.
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-fno-math-errno)
if(TT_NATIVE AND NOT TT_SANITIZE)
  include(CheckCCompilerFlag)
  check_c_compiler_flag(-march=native TT_HAVE_MARCH_NATIVE)
  if(TT_HAVE_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

find_package(GSL REQUIRED)

enable_testing()
add_subdirectory(kernel)
add_subdirectory(bindings)
add_subdirectory(tests)

# ---- installation: cmake --install build --prefix P ----
# P/bin/tentacle                    the host program
# P/lib/libtentacle.a               the kernel (static: see docs/install.md)
# P/include/tentacle/tentacle.h     its one public header
# P/lib/pkgconfig/tentacle.pc       for pkg-config (relocatable: ${pcfiledir})
# P/lib/lua/5.4/tentacle.so         the Lua C module (require "tentacle")
# P/share/lua/5.4/tentacle/*.lua    the Lua modules (require "tentacle.run", ...)
# P/share/lua/5.4/tentacle/writers/  the run's writers (require "tentacle.writers.frames")
# P/share/tentacle/protocols/*.lua  the protocols (tentacle run aster)
# P/share/tentacle/tentacle-paraview.py  a run in ParaView (pvpython)
# P/share/doc/tentacle/             README.md and docs/ (its links hold)
# The host finds the Lua modules and protocols relative to its own place
# (P/bin/..), so the prefix can move after installing.
set(TT_INSTALL_LUA_CMOD lib/lua/5.4)
set(TT_INSTALL_LUA_LMOD share/lua/5.4/tentacle)
# The kernel header a program compiles against: the public one only
# (docs/c-api.md); the others are the kernel's own.
set(TT_INSTALL_HEADERS ${PROJECT_SOURCE_DIR}/kernel/include/tentacle/tentacle.h)

set_target_properties(tt_kernel PROPERTIES OUTPUT_NAME tentacle)
install(TARGETS tentacle RUNTIME DESTINATION bin)
install(TARGETS tt_kernel ARCHIVE DESTINATION lib)
install(FILES ${TT_INSTALL_HEADERS} DESTINATION include/tentacle)
install(TARGETS tentacle_module LIBRARY DESTINATION ${TT_INSTALL_LUA_CMOD})
install(FILES ${TT_LUA_MODULES} DESTINATION ${TT_INSTALL_LUA_LMOD})
install(FILES ${TT_LUA_WRITERS} DESTINATION ${TT_INSTALL_LUA_LMOD}/writers)
install(FILES ${TT_PROTOCOLS} DESTINATION share/tentacle/protocols)
install(FILES bindings/paraview/tentacle-paraview.py DESTINATION share/tentacle)
# the documentation staged in the build tree as installed, so that the
# built program's --help names pages that exist
file(GLOB_RECURSE TT_DOCS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/docs
     ${PROJECT_SOURCE_DIR}/docs/*.md ${PROJECT_SOURCE_DIR}/docs/*.png)
configure_file(README.md ${TT_STAGE}/share/doc/tentacle/README.md COPYONLY)
foreach(f ${TT_DOCS})
  configure_file(docs/${f} ${TT_STAGE}/share/doc/tentacle/docs/${f} COPYONLY)
endforeach()
install(FILES README.md DESTINATION share/doc/tentacle)
install(DIRECTORY docs/ DESTINATION share/doc/tentacle/docs FILES_MATCHING PATTERN "*.md"
        PATTERN "*.png")

# tentacle.pc: the static kernel needs its dependencies on the link line,
# so they are Requires (not .private): pkg-config --cflags --libs tentacle
# (zlib and cairo when the kernel was built with them)
set(TT_PC_REQUIRES gsl)
get_target_property(tt_kernel_libs tt_kernel INTERFACE_LINK_LIBRARIES)
if("ZLIB::ZLIB" IN_LIST tt_kernel_libs)
  string(APPEND TT_PC_REQUIRES " zlib")
endif()
if("PkgConfig::CAIRO" IN_LIST tt_kernel_libs)
  string(APPEND TT_PC_REQUIRES " cairo")
endif()
configure_file(${PROJECT_SOURCE_DIR}/kernel/tentacle.pc.in ${PROJECT_BINARY_DIR}/tentacle.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/tentacle.pc DESTINATION lib/pkgconfig)

# The installed package from outside the source tree (tests/install/run.sh):
# the host runs a protocol, stock lua5.4 requires the modules, a C program
# links through pkg-config. Each installs into its own prefix under
# build/install-test.
find_program(TT_PKG_CONFIG NAMES pkg-config)
foreach(what host lua pkgconfig)
  add_test(NAME install_${what}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/install/run.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/install-test ${what})
  set_tests_properties(install_${what} PROPERTIES LABELS install TIMEOUT 120)
endforeach()
