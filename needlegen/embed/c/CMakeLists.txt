# CMakeLists.txt of a model exported by `needlegen export c` (the Makefile builds the same):
#   cmake -S . -B build && cmake --build build && ./build/example
# Targets: needlegen_model (static library), needlegen_model_shared, example.
cmake_minimum_required(VERSION 3.13)
project(needlegen_model C)

# a build from edited sources is refused (as needlegen's Python runtime refuses them)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/SHA256SUMS" NG_SUMS)
set(NG_FILES)
foreach(NG_LINE IN LISTS NG_SUMS)
  string(SUBSTRING "${NG_LINE}" 0 64 NG_WANT)
  string(SUBSTRING "${NG_LINE}" 66 -1 NG_FILE)
  list(APPEND NG_FILES "${NG_FILE}")
  if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${NG_FILE}")
    message(FATAL_ERROR "needlegen export: ${NG_FILE} is missing: export the model again with needlegen export c")
  endif()
  file(SHA256 "${CMAKE_CURRENT_SOURCE_DIR}/${NG_FILE}" NG_GOT)
  if(NOT NG_GOT STREQUAL NG_WANT)
    message(FATAL_ERROR "needlegen export: ${NG_FILE} differs from SHA256SUMS (edited after the export): export the model again with needlegen export c")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS SHA256SUMS ${NG_FILES})

set(NG_SOURCES model.c model_aux.c needlegen_model.c needlegen_linalg.c)
set_source_files_properties(model_aux.c PROPERTIES COMPILE_OPTIONS "-O0")
find_library(NG_LIBM m)

add_library(needlegen_model STATIC ${NG_SOURCES})
add_library(needlegen_model_shared SHARED ${NG_SOURCES})
if(NOT WIN32) # on Windows the DLL's import library would overwrite the static one of the same name
  set_target_properties(needlegen_model_shared PROPERTIES OUTPUT_NAME needlegen_model)
endif()
if(CMAKE_SYSTEM_NAME STREQUAL "Linux") # the library's own calls bind to its own definitions
  target_link_options(needlegen_model_shared PRIVATE "-Wl,-Bsymbolic")
endif()
foreach(NG_TARGET needlegen_model needlegen_model_shared)
  set_target_properties(${NG_TARGET} PROPERTIES C_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${NG_TARGET} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NG_LIBM)
    target_link_libraries(${NG_TARGET} PUBLIC ${NG_LIBM})
  endif()
endforeach()
target_compile_definitions(needlegen_model_shared PRIVATE NG_BUILD_SHARED)

add_executable(example example.c case.c)
target_link_libraries(example PRIVATE needlegen_model)
