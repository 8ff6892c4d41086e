# Host build of the C core alone: libraries and the C unit tests (ctest). The Python package builds the
# same sources through cffi (core/bindings/cffi_build.py).
cmake_minimum_required(VERSION 3.16)
project(omnicopter_core C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wdouble-promotion -Werror=implicit-function-declaration)
# No fused multiply-add contraction, said explicitly (as the Python build does, core/bindings/cffi_build.py):
# results must not depend on the compiler's default or the CPU.
add_compile_options(-ffp-contract=off)

option(OC_WERROR "Treat warnings as errors (CI)" OFF)
if(OC_WERROR)
  add_compile_options(-Werror)
endif()

option(OC_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
if(OC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

file(GLOB OC_MODEL_SOURCES CONFIGURE_DEPENDS core/model/*.c)
add_library(oc_model STATIC ${OC_MODEL_SOURCES})
target_include_directories(oc_model PUBLIC core/model)
target_link_libraries(oc_model PUBLIC m)

# fc/ builds alone (no model/ include path): the same sources go into the firmware.
file(GLOB OC_FC_SOURCES CONFIGURE_DEPENDS core/fc/*.c)
add_library(oc_fc STATIC ${OC_FC_SOURCES})
target_include_directories(oc_fc PUBLIC core/fc)
target_link_libraries(oc_fc PUBLIC m)

file(GLOB OC_SIM_SOURCES CONFIGURE_DEPENDS core/sim/*.c)
add_library(oc_sim STATIC ${OC_SIM_SOURCES})
target_include_directories(oc_sim PUBLIC core/sim)
target_link_libraries(oc_sim PUBLIC oc_model oc_fc)
find_package(OpenMP COMPONENTS C)
if(OpenMP_C_FOUND)
  target_link_libraries(oc_sim PUBLIC OpenMP::OpenMP_C)
endif()

enable_testing()
file(GLOB OC_TESTS CONFIGURE_DEPENDS core/tests/test_*.c)
foreach(src ${OC_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE oc_sim oc_model oc_fc)
  # test_sim flies the parameter block the firmware flies
  target_include_directories(${name} PRIVATE firmware/generated)
  add_test(NAME ${name} COMMAND ${name})
endforeach()
