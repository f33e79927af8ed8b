# clients.imgui_dx9_vs_gl: Dear ImGui's DX9 backend (Debian's libimgui-dev)
# on soft9 against its OpenGL2 backend on Mesa's llvmpipe (OSMesa,
# libosmesa6-dev). scripts/deps.sh test installs both.
include(${PROJECT_SOURCE_DIR}/cmake/imgui.cmake)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SOFT9_OSMESA IMPORTED_TARGET osmesa)
endif()

if(NOT SOFT9_IMGUI_FOUND OR NOT SOFT9_OSMESA_FOUND)
  # The suite says what is missing rather than skipping the check silently.
  add_test(NAME clients.imgui_dx9_vs_gl
    COMMAND sh -c "echo 'libimgui-dev and libosmesa6-dev are needed (bash scripts/deps.sh test)'; exit 1")
  return()
endif()

add_executable(imgui_dx9_vs_gl
  imgui_dx9_vs_gl.cpp demo_script.cpp dx9_run.cpp dx9_state_snapshot.cpp gl2_run.cpp child_process.cpp image_compare.cpp
  ${SOFT9_IMGUI_BACKEND_SOURCE_DIR}/imgui_impl_opengl2.cpp)
target_compile_options(imgui_dx9_vs_gl PRIVATE ${SOFT9_WARNINGS})
target_link_libraries(imgui_dx9_vs_gl PRIVATE soft9_imgui_dx9 soft9_imgui soft9 PkgConfig::SOFT9_OSMESA PNG::PNG)
add_test(NAME clients.imgui_dx9_vs_gl
  COMMAND imgui_dx9_vs_gl ${CMAKE_CURRENT_BINARY_DIR}/output)
set_tests_properties(clients.imgui_dx9_vs_gl PROPERTIES TIMEOUT 300)
