cmake_minimum_required(VERSION 3.18)
project(tentacle VERSION 0.1.0 LANGUAGES C)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TT_WERROR "Treat warnings as errors" OFF)
option(TT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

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
# -O2 keeps floating point strict (no -ffast-math): same seed, same bits.
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")

find_package(GSL REQUIRED)

enable_testing()
add_subdirectory(kernel)
add_subdirectory(tests)
