# The public headers compile warning-free in every mode programs use.
add_test(NAME headers.warning_free
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
