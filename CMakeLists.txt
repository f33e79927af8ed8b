cmake_minimum_required(VERSION 3.20)
project(soft9 VERSION 0.1.0 LANGUAGES C CXX)

# soft9: Direct3D 9 on the CPU. See docs/architecture.md for the layers.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SOFT9_BUILD_TESTS "Build the test suite" ON)
option(SOFT9_BUILD_SAMPLES "Build the sample programs" ON)

include(GNUInstallDirs)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)

set(SOFT9_WARNINGS -Wall -Wextra)

# ---- libsoft9 -------------------------------------------------------------
file(GLOB_RECURSE SOFT9_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/api/*.cpp
  ${PROJECT_SOURCE_DIR}/src/core/*.cpp
  ${PROJECT_SOURCE_DIR}/src/wsi/*.cpp)
# One set of objects, two libraries: the shared libsoft9 that programs link
# (only the API exported) and a static copy the unit tests link, so that they
# can test internal modules (formats, clear, scheduling) directly.
# The shader JIT (src/core/shader/shader_jit*, docs/architecture.md): LLVM
# 15's ORC LLJIT from llvm-15-dev, linked as the shared libLLVM-15. Without
# it the interpreter runs every shader.
find_package(LLVM 15 CONFIG QUIET HINTS /usr/lib/llvm-15/lib/cmake/llvm)
if(LLVM_FOUND)
  find_library(SOFT9_LLVM_LIBRARY NAMES LLVM-15 LLVM HINTS ${LLVM_LIBRARY_DIR} NO_DEFAULT_PATH)
endif()
if(SOFT9_LLVM_LIBRARY)
  set(SOFT9_SHADER_JIT_DEFAULT ON)
else()
  set(SOFT9_SHADER_JIT_DEFAULT OFF)
endif()
option(SOFT9_SHADER_JIT "Compile shaders with LLVM 15 (llvm-15-dev)" ${SOFT9_SHADER_JIT_DEFAULT})
if(SOFT9_SHADER_JIT AND NOT SOFT9_LLVM_LIBRARY)
  message(WARNING "soft9: SOFT9_SHADER_JIT needs LLVM 15 (llvm-15-dev): built without the shader JIT")
  set(SOFT9_SHADER_JIT OFF)
endif()
set(SOFT9_JIT_LLVM_SOURCES
  ${PROJECT_SOURCE_DIR}/src/core/shader/shader_jit_compiler.cpp
  ${PROJECT_SOURCE_DIR}/src/core/shader/shader_jit_runtime.cpp)
if(SOFT9_SHADER_JIT)
  # Only the files that talk to LLVM see its headers.
  set_source_files_properties(${SOFT9_JIT_LLVM_SOURCES} PROPERTIES COMPILE_OPTIONS "-isystem;${LLVM_INCLUDE_DIRS}")
  set_source_files_properties(src/core/shader/shader_jit.cpp PROPERTIES COMPILE_DEFINITIONS SOFT9_HAVE_SHADER_JIT=1)
  set(SOFT9_JIT_LIBRARIES ${SOFT9_LLVM_LIBRARY})
else()
  list(REMOVE_ITEM SOFT9_SOURCES ${SOFT9_JIT_LLVM_SOURCES})
  set(SOFT9_JIT_LIBRARIES)
endif()
add_library(soft9_objects OBJECT ${SOFT9_SOURCES})
target_include_directories(soft9_objects
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_compile_options(soft9_objects PRIVATE ${SOFT9_WARNINGS})
target_compile_definitions(soft9_objects PRIVATE
  SOFT9_LIBRARY_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  SOFT9_LIBRARY_VERSION_MINOR=${PROJECT_VERSION_MINOR}
  SOFT9_LIBRARY_VERSION_PATCH=${PROJECT_VERSION_PATCH})
set_target_properties(soft9_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(soft9_objects PUBLIC PNG::PNG Threads::Threads)
# SDL windows (docs/sdl-windows.md): SDL2's headers at build time only; the
# library is found at run time in programs that load it (dlopen), never linked.
option(SOFT9_SDL2 "Present to SDL2 windows (needs SDL2's headers to build)" ON)
if(SOFT9_SDL2)
  find_package(SDL2 CONFIG QUIET)
  if(SDL2_FOUND AND SDL2_INCLUDE_DIR)
    # Only the files that talk to SDL see its headers.
    set_source_files_properties(src/wsi/sdl_library.cpp src/wsi/sdl_window.cpp src/wsi/sdl_display_modes.cpp PROPERTIES
      INCLUDE_DIRECTORIES ${SDL2_INCLUDE_DIR} COMPILE_DEFINITIONS SOFT9_HAVE_SDL2_HEADERS=1)
  else()
    message(STATUS "soft9: SDL2 headers not found (libsdl2-dev): built without SDL window support")
  endif()
endif()

add_library(soft9 SHARED $<TARGET_OBJECTS:soft9_objects>)
add_library(soft9::soft9 ALIAS soft9)
target_include_directories(soft9 PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(soft9 PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(soft9 PRIVATE PNG::PNG Threads::Threads ${CMAKE_DL_LIBS} ${SOFT9_JIT_LIBRARIES})
target_link_options(soft9 PRIVATE -Wl,--no-undefined)

add_library(soft9_internal STATIC $<TARGET_OBJECTS:soft9_objects>)
target_include_directories(soft9_internal PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(soft9_internal PUBLIC PNG::PNG Threads::Threads ${CMAKE_DL_LIBS} ${SOFT9_JIT_LIBRARIES})

# ---- libsoft9x: the D3DX9 subset (shader assembler and disassembler) -----
file(GLOB SOFT9X_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/x/*.cpp)
add_library(soft9x_objects OBJECT ${SOFT9X_SOURCES})
target_include_directories(soft9x_objects
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_compile_options(soft9x_objects PRIVATE ${SOFT9_WARNINGS})
set_target_properties(soft9x_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The image file decoders and encoders of the texture functions: stb_image
# and stb_image_write (Debian's libstb-dev), compiled into libsoft9x.
find_path(SOFT9_STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
target_include_directories(soft9x_objects PRIVATE ${SOFT9_STB_INCLUDE_DIR})
# ID3DXFont rasterizes Debian's DejaVu fonts (fonts-dejavu-core) with
# FreeType (libfreetype-dev).
find_package(Freetype REQUIRED)
target_link_libraries(soft9x_objects PRIVATE Freetype::Freetype)
# The token parser, the validator, the mnemonic tables and the format table
# and texel codecs are libsoft9 modules that libsoft9 does not export;
# libsoft9x links its own (hidden) copy of them.
add_library(soft9x_core_objects OBJECT
  ${PROJECT_SOURCE_DIR}/src/core/shader/shader_bytecode.cpp
  ${PROJECT_SOURCE_DIR}/src/core/shader/shader_mnemonics.cpp
  ${PROJECT_SOURCE_DIR}/src/core/shader/shader_validation.cpp
  # The texel codecs and the format table, for D3DX's texture loaders.
  ${PROJECT_SOURCE_DIR}/src/core/format/format_table.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/texel_codec.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/packed_codec.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/palette_codec.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/yuv_codec.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/dxt_codec.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/dxt_encoder.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/half_float.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/srgb_transfer.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format/color_codec.cpp)
target_include_directories(soft9x_core_objects PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_compile_options(soft9x_core_objects PRIVATE ${SOFT9_WARNINGS})
set_target_properties(soft9x_core_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(soft9x SHARED $<TARGET_OBJECTS:soft9x_objects> $<TARGET_OBJECTS:soft9x_core_objects>)
add_library(soft9::soft9x ALIAS soft9x)
target_include_directories(soft9x PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# $ORIGIN: an installed libsoft9x finds the libsoft9 next to it, wherever
# the prefix is.
set_target_properties(soft9x PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  INSTALL_RPATH "$ORIGIN")
target_link_libraries(soft9x PUBLIC soft9 PRIVATE Freetype::Freetype)
target_link_options(soft9x PRIVATE -Wl,--no-undefined)

# The unit tests link libsoft9x's own objects next to soft9_internal (which
# has the core ones).
add_library(soft9x_internal STATIC $<TARGET_OBJECTS:soft9x_objects>)
target_include_directories(soft9x_internal PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(soft9x_internal PUBLIC soft9_internal Freetype::Freetype)

# ---- programs ------------------------------------------------------------
add_subdirectory(tools)
if(SOFT9_BUILD_SAMPLES)
  add_subdirectory(samples)
  add_subdirectory(bench)
endif()

if(SOFT9_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Fuzz targets (fuzz/: libFuzzer with clang, replay drivers with any
# compiler; scripts/fuzz.sh builds and runs them).
option(SOFT9_BUILD_FUZZERS "Build the fuzz targets (libFuzzer ones with clang)" OFF)
if(SOFT9_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- install: headers, library, pkg-config and CMake package --------------
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(TARGETS soft9 soft9x EXPORT soft9Targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT soft9Targets NAMESPACE soft9:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/soft9)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/soft9Config.cmake.in ${PROJECT_BINARY_DIR}/soft9Config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/soft9)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/soft9ConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/soft9Config.cmake ${PROJECT_BINARY_DIR}/soft9ConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/soft9)
# soft9.pc finds its prefix relative to itself, so an installed tree works
# wherever `cmake --install --prefix` put it.
file(RELATIVE_PATH SOFT9_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" SOFT9_PC_TO_PREFIX "${SOFT9_PC_TO_PREFIX}")
configure_file(cmake/soft9.pc.in ${PROJECT_BINARY_DIR}/soft9.pc @ONLY)
configure_file(cmake/soft9x.pc.in ${PROJECT_BINARY_DIR}/soft9x.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/soft9.pc ${PROJECT_BINARY_DIR}/soft9x.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
