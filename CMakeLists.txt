cmake_minimum_required(VERSION 3.18)
project(tentacle VERSION 0.1.0 LANGUAGES C)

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
