# ABI test: soft9's headers against the Windows SDK's values, sizes, offsets
# and vtable order, with Debian's mingw-w64 headers as the oracle.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(SOFT9_MINGW_CC x86_64-w64-mingw32-gcc REQUIRED)
add_test(NAME abi.windows_sdk_agreement
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/abi_check.py
          --include ${PROJECT_SOURCE_DIR}/include
          --work ${CMAKE_CURRENT_BINARY_DIR}/probe
          --cc ${CMAKE_C_COMPILER} --mingw-cc ${SOFT9_MINGW_CC})
