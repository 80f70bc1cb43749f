# tb_embed_files(OUT_VAR FILES f... LISTED_IN cmake_file FOUND_GLOB glob HEADER h FUNCTION fn COMMENT text)
# Embeds the FILES (paths relative to the project root) into a generated
# source (cmake/embed_files.cmake writes it at build time) defining FUNCTION,
# declared in HEADER; OUT_VAR gets the source's path. Every file matching
# FOUND_GLOB (relative to the calling folder) must be listed: one left out
# would be silently missing from the binary.
function(tb_embed_files out_var)
  cmake_parse_arguments(E "" "LISTED_IN;FOUND_GLOB;HEADER;FUNCTION;COMMENT" "FILES" ${ARGN})
  file(GLOB found RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${E_FOUND_GLOB})
  foreach(file IN LISTS found)
    if(NOT file IN_LIST E_FILES)
      message(FATAL_ERROR "${file}: add it to the list in ${E_LISTED_IN}")
    endif()
  endforeach()
  set(absolute)
  foreach(file IN LISTS E_FILES)
    list(APPEND absolute ${PROJECT_SOURCE_DIR}/${file})
  endforeach()
  string(REPLACE ";" "|" arg "${E_FILES}")
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${E_FUNCTION}_data.cpp)
  add_custom_command(OUTPUT ${source}
    COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${source} -DFILES=${arg}
            -DHEADER=${E_HEADER} -DFUNCTION=${E_FUNCTION} -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${absolute} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "${E_COMMENT}"
    VERBATIM)
  set(${out_var} ${source} PARENT_SCOPE)
endfunction()
