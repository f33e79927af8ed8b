# Dear ImGui as Debian's libimgui-dev ships it: the headers, libimgui.a
# (the core, the demo window, some backends) and the backends' sources as
# examples. imgui_impl_dx9.cpp is not in libimgui.a; tests/clients/imgui and
# samples/imgui_demo compile it, unmodified, from the package's path against
# soft9's d3d9.h (target soft9_imgui_dx9). Sets SOFT9_IMGUI_FOUND in the
# including directory (each includer gets it; the targets are made once).

find_path(SOFT9_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui)
find_path(SOFT9_IMGUI_BACKEND_INCLUDE_DIR imgui_impl_dx9.h PATH_SUFFIXES imgui/backends)
find_library(SOFT9_IMGUI_LIBRARY NAMES libimgui.a imgui)
# Debian builds libimgui.a without its stb copies: libstb (libstb-dev) has them.
find_library(SOFT9_IMGUI_STB_LIBRARY stb)
find_path(SOFT9_IMGUI_BACKEND_SOURCE_DIR imgui_impl_dx9.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH)

if(SOFT9_IMGUI_INCLUDE_DIR AND SOFT9_IMGUI_BACKEND_INCLUDE_DIR AND SOFT9_IMGUI_LIBRARY AND SOFT9_IMGUI_STB_LIBRARY
   AND SOFT9_IMGUI_BACKEND_SOURCE_DIR)
  set(SOFT9_IMGUI_FOUND TRUE)
endif()
if(SOFT9_IMGUI_FOUND AND NOT TARGET soft9_imgui)
  # The ImGui core: headers and libimgui.a.
  add_library(soft9_imgui INTERFACE)
  target_include_directories(soft9_imgui INTERFACE ${SOFT9_IMGUI_INCLUDE_DIR} ${SOFT9_IMGUI_BACKEND_INCLUDE_DIR})
  target_link_libraries(soft9_imgui INTERFACE ${SOFT9_IMGUI_LIBRARY} ${SOFT9_IMGUI_STB_LIBRARY} m)
  # The DX9 renderer backend on soft9.
  add_library(soft9_imgui_dx9 STATIC ${SOFT9_IMGUI_BACKEND_SOURCE_DIR}/imgui_impl_dx9.cpp)
  target_link_libraries(soft9_imgui_dx9 PUBLIC soft9_imgui soft9)
  target_compile_options(soft9_imgui_dx9 PRIVATE ${SOFT9_WARNINGS})
elseif(NOT SOFT9_IMGUI_FOUND)
  set(SOFT9_IMGUI_FOUND FALSE)
  message(STATUS "soft9: Dear ImGui (libimgui-dev) not found: no ImGui client test or sample")
endif()
