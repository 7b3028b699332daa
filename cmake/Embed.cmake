# vh_embed(TARGET name FILES a b ... [NAMESPACE ns HEADER h]): writes a source
# whose ns::embedded_file(name) returns the bytes of each listed file (and
# ns::names() lists them), so the binary needs no data files beside it; ns and
# the header h declaring them default to vh::data and vh/data/embedded.h. The
# files are re-embedded whenever they change.
set(VH_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedFiles.cmake)

function(vh_embed target)
  cmake_parse_arguments(ARG "" "NAMESPACE;HEADER" "FILES" ${ARGN})
  if(NOT ARG_NAMESPACE)
    set(ARG_NAMESPACE vh::data)
  endif()
  if(NOT ARG_HEADER)
    set(ARG_HEADER vh/data/embedded.h)
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded.cpp)
  set(abs_files "")
  foreach(f IN LISTS ARG_FILES)
    list(APPEND abs_files ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
  string(REPLACE ";" "|" joined "${abs_files}")
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} "-DINPUTS=${joined}" -DNAMESPACE=${ARG_NAMESPACE} -DHEADER=${ARG_HEADER}
            -P ${VH_EMBED_SCRIPT}
    DEPENDS ${abs_files} ${VH_EMBED_SCRIPT}
    COMMENT "Embedding data files"
    VERBATIM)
  set(${target}_EMBEDDED_SOURCE ${out} PARENT_SCOPE)
endfunction()
